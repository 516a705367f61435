#include <gfo/solvers/options.hpp>

#include <charconv>
#include <stdexcept>

#include <gfo/common/suggest.hpp>

namespace gfo {

void refuse_option(std::string_view solver, std::string_view name, std::string_view value,
                   std::string_view rule) {
  throw std::invalid_argument("solver '" + std::string(solver) + "': parameter '" +
                              std::string(name) + "' is '" + std::string(value) + "'; expected " +
                              std::string(rule));
}

namespace detail {

std::optional<long long> parse_integer(std::string_view text) {
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<double> parse_real(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::string format_integer(long long value) {
  return std::to_string(value);
}

std::string number_rule(bool integer, const std::optional<std::string>& min, bool min_open,
                        const std::optional<std::string>& max, bool max_open) {
  const std::string kind = integer ? "a whole number" : "a number";
  if (min && max)
    return kind + " in " + (min_open ? "(" : "[") + *min + ", " + *max + (max_open ? ")" : "]");
  // A real with an open end is said to be finite: infinity is refused too.
  const std::string open_kind = integer ? kind : "a finite number";
  if (min) return open_kind + (min_open ? " > " : " >= ") + *min;
  if (max) return open_kind + (max_open ? " < " : " <= ") + *max;
  return open_kind;
}

std::string choice_rule(const std::vector<std::string_view>& names) {
  return join_alternatives(std::vector<std::string>(names.begin(), names.end()));
}

void refuse_unknown(std::string_view solver, std::string_view name,
                    const std::vector<std::string>& known) {
  std::string message =
      "solver '" + std::string(solver) + "': unknown parameter '" + std::string(name) + "'";
  if (known.empty()) {
    message += "; it takes no parameters";
  } else {
    message += "; did you mean " + join_alternatives(closest_matches(name, known)) +
               "? (known: " + join_alternatives(known) + ")";
  }
  throw std::invalid_argument(message);
}

}  // namespace detail

}  // namespace gfo
