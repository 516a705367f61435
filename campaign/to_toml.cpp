// Writing a campaign as a campaign file that parse_campaign reads back to the same campaign.
#include <gfo/campaign/campaign_file.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <gfo/common/format.hpp>

namespace gfo::campaign {

namespace {

std::string toml_string(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      quoted += escape;
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

// Bare keys are [A-Za-z0-9_-]+; anything else is quoted.
std::string toml_key(const std::string& key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  return bare ? key : toml_string(key);
}

// The shortest text that reads back to `value`. A whole number in the shortest form is a TOML
// integer, which must fit in 64 bits: beyond, the exponent form (1.9999999999995138e+19).
std::string toml_real(double value) {
  const std::string text = format_real(value);
  if (text.find_first_not_of("-0123456789") != std::string::npos || std::fabs(value) < 0x1p62)
    return text;
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific);
  return std::string(buffer, result.ptr);
}

std::string toml_list(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    text += (i ? ", " : "") + toml_real(values[i]);
  return text + "]";
}

}  // namespace

std::string to_toml(const CampaignSpec& spec) {
  std::string text = "# gfobench campaign (" + spec.file + ")\n";
  text += "name = " + toml_string(spec.name) + "\n";
  if (!spec.budget_by_dimension.empty()) {
    std::string budgets;
    for (const auto& [dimension, budget] : spec.budget_by_dimension)
      budgets += (budgets.empty() ? "" : ", ") + std::to_string(dimension) + " = " +
                 std::to_string(budget);
    text += "budget_by_dimension = { " + budgets + " }  # evaluations per trial, by dimension\n";
  } else if (spec.budget_per_dimension) {
    text += "budget_per_dimension = " + std::to_string(*spec.budget_per_dimension) +
            "  # evaluations per trial: this times the problem's dimension\n";
  } else {
    text += "budget = " + std::to_string(spec.budget) + "  # evaluations per trial\n";
  }
  bool consecutive = true;
  for (std::size_t r = 0; r < spec.repetitions.size(); ++r)
    consecutive = consecutive && spec.repetitions[r] == r + 1;
  if (consecutive) {
    text += "repetitions = " + std::to_string(spec.repetitions.size()) + "\n";
  } else {
    text += "seeds = [";
    for (std::size_t r = 0; r < spec.repetitions.size(); ++r)
      text += (r ? ", " : "") + std::to_string(spec.repetitions[r]);
    text += "]\n";
  }
  text += "seed = " + std::to_string(spec.seed) + "  # campaign seed\n";
  if (spec.max_wall_seconds)
    text += "max_wall_seconds = " + toml_real(*spec.max_wall_seconds) + "\n";
  if (spec.record_points != 0)
    text += "record_points = " + std::to_string(spec.record_points) + "\n";
  if (!spec.suite) {
    text += "problems = [\n";
    for (const auto& problem : spec.problems)
      text += "  " + toml_string(problem) + ",\n";
    text += "]\n";
  }
  text += "solvers = [\n";
  for (const auto& solver : spec.solvers) {
    if (solver.label == solver.id && solver.options.empty()) {
      text += "  " + toml_string(solver.id) + ",\n";
      continue;
    }
    text += "  { id = " + toml_string(solver.id);
    if (solver.label != solver.id) text += ", label = " + toml_string(solver.label);
    for (const auto& [key, value] : solver.options)
      text += ", " + toml_key(key) + " = " + toml_string(value);
    text += " },\n";
  }
  text += "]\n";
  if (spec.target_precisions == coco_target_precisions()) {
    text += "targets = \"bbob\"  # COCO's 51 targets f_opt + 10^k, k = 2, 1.8, ..., -8\n";
  } else if (!spec.target_precisions.empty()) {
    text += "relative_targets = " + toml_list(spec.target_precisions) +
            "  # distances above each problem's f_opt\n";
  }
  if (spec.stop_at_final_target != (spec.target_precisions == coco_target_precisions()))
    text += std::string("stop_at_final_target = ") +
            (spec.stop_at_final_target ? "true" : "false") +
            "  # a trial ends once it reaches its problem's smallest target\n";
  if (spec.suite) {
    const auto list = [](const auto& values) {
      std::string items;
      for (const auto& value : values)
        items += (items.empty() ? "" : ", ") + std::to_string(value);
      return "[" + items + "]";
    };
    text += "\n[suite]\nname = " + toml_string(spec.suite->name) + "\n";
    text += "functions = " + list(spec.suite->functions) + "\n";
    text += "dimensions = " + list(spec.suite->dimensions) + "\n";
    text += "instances = " + list(spec.suite->instances) + "\n";
  }
  if (!spec.targets.empty() && spec.target_precisions.empty()) {
    text += "\n[targets]  # per problem: f values, a trial reaches one when its best f <= it\n";
    for (const auto& problem : spec.problems) {
      const auto found = spec.targets.find(problem);
      if (found != spec.targets.end())
        text += toml_string(problem) + " = " + toml_list(found->second) + "\n";
    }
  }
  return text;
}

}  // namespace gfo::campaign
