#include "bench/report/trial_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gfo::report {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double weight = position - static_cast<double>(below);
  if (weight == 0.0 || values[below] == values[above]) return values[below];
  return values[below] + weight * (values[above] - values[below]);
}

TargetStatistics target_statistics(std::span<const campaign::Trial* const> trials,
                                   std::size_t index) {
  TargetStatistics s;
  s.trials = trials.size();
  double evaluations = 0.0;
  for (const campaign::Trial* trial : trials) {
    if (index < trial->evaluations_to_target.size())
      s.target = trial->evaluations_to_target[index].target;
    const double hit = evaluations_to_target(*trial, index);
    if (std::isfinite(hit)) {
      ++s.successes;
      evaluations += hit;
    } else {
      evaluations += static_cast<double>(trial->run.evaluations);
    }
  }
  s.success_rate =
      s.trials ? static_cast<double>(s.successes) / static_cast<double>(s.trials) : 0.0;
  s.ert = s.successes ? evaluations / static_cast<double>(s.successes) : kInfinity;
  return s;
}

std::optional<std::size_t> target_index(const campaign::Trial& trial, double target) {
  for (std::size_t i = 0; i < trial.evaluations_to_target.size(); ++i)
    if (trial.evaluations_to_target[i].target == target) return i;
  return std::nullopt;
}

double evaluations_to_target(const campaign::Trial& trial, std::size_t index) {
  if (index >= trial.evaluations_to_target.size()) return kInfinity;
  const auto& hit = trial.evaluations_to_target[index].evaluations;
  return hit ? static_cast<double>(*hit) : kInfinity;
}

std::string format_value(double value, int significant_digits) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  return buffer;
}

}  // namespace gfo::report
