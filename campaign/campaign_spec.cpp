#include <gfo/campaign/campaign_spec.hpp>

#include <charconv>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <gfo/common/json_number.hpp>
#include <gfo/solvers/random.hpp>

namespace gfo::campaign {

std::vector<std::string> SuiteSpec::problem_ids() const {
  std::vector<std::string> ids;
  ids.reserve(dimensions.size() * functions.size() * instances.size());
  for (const std::size_t dimension : dimensions)
    for (const int function : functions)
      for (const std::uint64_t instance : instances)
        ids.push_back("bbob-f" + std::to_string(function) + "-" + std::to_string(dimension) +
                      ":instance=" + std::to_string(instance));
  return ids;
}

const std::vector<double>& coco_target_precisions() {
  // Decimal literals, each the double nearest to 10^k: no pow, whose last bit may depend on
  // the CPU's code path.
  static const std::vector<double> precisions = {
      1.0000000000000000e2,  6.3095734448019325e1,  3.9810717055349725e1,  2.5118864315095801e1,
      1.5848931924611135e1,  1.0000000000000000e1,  6.3095734448019325e0,  3.9810717055349725e0,
      2.5118864315095801e0,  1.5848931924611135e0,  1.0000000000000000e0,  6.3095734448019325e-1,
      3.9810717055349725e-1, 2.5118864315095801e-1, 1.5848931924611135e-1, 1.0000000000000000e-1,
      6.3095734448019325e-2, 3.9810717055349725e-2, 2.5118864315095801e-2, 1.5848931924611135e-2,
      1.0000000000000000e-2, 6.3095734448019325e-3, 3.9810717055349725e-3, 2.5118864315095801e-3,
      1.5848931924611135e-3, 1.0000000000000000e-3, 6.3095734448019325e-4, 3.9810717055349725e-4,
      2.5118864315095801e-4, 1.5848931924611135e-4, 1.0000000000000000e-4, 6.3095734448019325e-5,
      3.9810717055349725e-5, 2.5118864315095801e-5, 1.5848931924611135e-5, 1.0000000000000000e-5,
      6.3095734448019325e-6, 3.9810717055349725e-6, 2.5118864315095801e-6, 1.5848931924611135e-6,
      1.0000000000000000e-6, 6.3095734448019325e-7, 3.9810717055349725e-7, 2.5118864315095801e-7,
      1.5848931924611135e-7, 1.0000000000000000e-7, 6.3095734448019325e-8, 3.9810717055349725e-8,
      2.5118864315095801e-8, 1.5848931924611135e-8, 1.0000000000000000e-8,
  };
  return precisions;
}

std::uint64_t trial_budget(const CampaignSpec& spec, std::size_t dimension) {
  if (const auto listed = spec.budget_by_dimension.find(dimension);
      listed != spec.budget_by_dimension.end())
    return listed->second;
  if (spec.budget_per_dimension)
    return *spec.budget_per_dimension * static_cast<std::uint64_t>(dimension);
  return spec.budget;
}

std::string budget_description(const CampaignSpec& spec) {
  constexpr const char* per_trial = " evaluations per trial";
  if (!spec.budget_by_dimension.empty()) {
    std::string text;
    for (const auto& [dimension, budget] : spec.budget_by_dimension)
      text +=
          (text.empty() ? "" : ", ") + std::to_string(dimension) + "-D " + std::to_string(budget);
    return text + per_trial;
  }
  if (spec.budget_per_dimension)
    return std::to_string(*spec.budget_per_dimension) + " x D" + per_trial + " (the largest " +
           std::to_string(spec.budget) + ")";
  return std::to_string(spec.budget) + per_trial;
}

TrialKey trial_key(const CampaignSpec& spec, std::size_t trial_index) {
  const std::size_t repetitions = spec.repetitions.size();
  const std::size_t solvers = spec.solvers.size();
  TrialKey key;
  key.repetition_index = trial_index % repetitions;
  key.solver_index = (trial_index / repetitions) % solvers;
  key.problem_index = trial_index / (repetitions * solvers);
  return key;
}

std::uint64_t trial_seed(std::uint64_t campaign_seed, const std::string& problem,
                         const std::string& solver_label, std::uint64_t repetition) {
  // Chained so that ("ab", "c") and ("a", "bc") differ.
  std::uint64_t seed = derive_seed(campaign_seed, problem);
  seed = derive_seed(seed, solver_label);
  return derive_seed(seed, repetition);
}

namespace {

nlohmann::json solver_json(const SolverEntry& solver) {
  return {{"label", solver.label}, {"id", solver.id}, {"options", solver.options}};
}

template <typename T>
constexpr bool is_list_of_whole_numbers = false;
template <typename T>
constexpr bool is_list_of_whole_numbers<std::vector<T>> = std::is_integral_v<T>;

template <typename T>
T field(const nlohmann::json& json, const char* name, const char* expected) {
  if (!json.contains(name))
    throw std::invalid_argument("campaign: field '" + std::string(name) + "' is missing");
  try {
    const auto& value = json.at(name);
    if constexpr (std::is_integral_v<T>) {
      return whole_number<T>(value, "campaign: field '" + std::string(name) + "'");
    } else if constexpr (is_list_of_whole_numbers<T>) {
      if (!value.is_array()) throw std::invalid_argument("not a list");
      T numbers;
      for (const auto& number : value)
        numbers.push_back(whole_number<typename T::value_type>(number, name));
      return numbers;
    } else {
      return value.get<T>();
    }
  } catch (const std::exception&) {
    throw std::invalid_argument("campaign: field '" + std::string(name) + "' is " +
                                json.at(name).dump() + "; expected " + expected);
  }
}

}  // namespace

nlohmann::json identity_json(const CampaignSpec& spec) {
  nlohmann::json solvers = nlohmann::json::array();
  for (const auto& solver : spec.solvers)
    solvers.push_back(solver_json(solver));
  nlohmann::json targets = nlohmann::json::object();
  for (const auto& [problem, values] : spec.targets)
    targets[problem] = values;
  nlohmann::json json = {
      {"name", spec.name},
      {"seed", spec.seed},
      {"budget", spec.budget},
      {"repetitions", spec.repetitions},
      {"problems", spec.problems},
      {"solvers", solvers},
      {"targets", targets},
      {"max_wall_seconds",
       spec.max_wall_seconds ? nlohmann::json(*spec.max_wall_seconds) : nlohmann::json(nullptr)},
      {"record_points", spec.record_points},
  };
  // Only when set, so that a campaign without them keeps the identity it always had.
  if (spec.budget_per_dimension) json["budget_per_dimension"] = *spec.budget_per_dimension;
  if (!spec.budget_by_dimension.empty()) {
    nlohmann::json budgets = nlohmann::json::object();
    for (const auto& [dimension, budget] : spec.budget_by_dimension)
      budgets[std::to_string(dimension)] = budget;
    json["budget_by_dimension"] = budgets;
  }
  if (spec.suite)
    json["suite"] = {{"name", spec.suite->name},
                     {"functions", spec.suite->functions},
                     {"dimensions", spec.suite->dimensions},
                     {"instances", spec.suite->instances}};
  if (!spec.target_precisions.empty()) json["target_precisions"] = spec.target_precisions;
  if (spec.stop_at_final_target) json["stop_at_final_target"] = true;
  return json;
}

nlohmann::json to_json(const CampaignSpec& spec) {
  nlohmann::json json = identity_json(spec);
  json["file"] = spec.file;
  json["jobs"] = spec.jobs;
  return json;
}

CampaignSpec campaign_from_json(const nlohmann::json& json) {
  if (!json.is_object()) throw std::invalid_argument("campaign: expected an object");
  CampaignSpec spec;
  spec.name = field<std::string>(json, "name", "a string");
  spec.file = json.value("file", std::string("unknown"));
  spec.seed = field<std::uint64_t>(json, "seed", "a whole number");
  spec.budget = field<std::uint64_t>(json, "budget", "a whole number");
  spec.repetitions =
      field<std::vector<std::uint64_t>>(json, "repetitions", "a list of whole numbers");
  spec.problems = field<std::vector<std::string>>(json, "problems", "a list of problem ids");
  const auto solvers = field<nlohmann::json>(json, "solvers", "a list");
  if (!solvers.is_array()) throw std::invalid_argument("campaign: field 'solvers' is not a list");
  for (const auto& solver : solvers) {
    SolverEntry entry;
    entry.label = field<std::string>(solver, "label", "a string");
    entry.id = field<std::string>(solver, "id", "a string");
    entry.options = solver.contains("options")
                        ? field<ParameterMap>(solver, "options", "an object of strings")
                        : ParameterMap{};
    spec.solvers.push_back(std::move(entry));
  }
  spec.targets = field<std::map<std::string, std::vector<double>>>(json, "targets",
                                                                   "an object of lists of numbers");
  if (json.contains("max_wall_seconds") && !json.at("max_wall_seconds").is_null())
    spec.max_wall_seconds = field<double>(json, "max_wall_seconds", "a number or null");
  spec.record_points =
      json.contains("record_points")
          ? whole_number<std::size_t>(json.at("record_points"), "campaign: field 'record_points'")
          : 0;
  spec.jobs = json.contains("jobs")
                  ? whole_number<unsigned>(json.at("jobs"), "campaign: field 'jobs'")
                  : 0u;
  if (json.contains("budget_per_dimension"))
    spec.budget_per_dimension =
        field<std::uint64_t>(json, "budget_per_dimension", "a whole number");
  if (json.contains("budget_by_dimension")) {
    const auto budgets = field<nlohmann::json>(json, "budget_by_dimension", "an object");
    if (!budgets.is_object())
      throw std::invalid_argument("campaign: field 'budget_by_dimension' is not an object");
    for (const auto& [dimension, budget] : budgets.items()) {
      std::size_t d = 0;
      const auto [end, error] =
          std::from_chars(dimension.data(), dimension.data() + dimension.size(), d);
      if (error != std::errc() || end != dimension.data() + dimension.size() || d == 0)
        throw std::invalid_argument("campaign: budget_by_dimension has key '" + dimension +
                                    "'; expected a dimension (a whole number >= 1)");
      spec.budget_by_dimension[d] =
          whole_number<std::uint64_t>(budget, "campaign: budget_by_dimension." + dimension);
    }
  }
  if (json.contains("suite")) {
    const auto suite = field<nlohmann::json>(json, "suite", "an object");
    if (!suite.is_object()) throw std::invalid_argument("campaign: field 'suite' is not an object");
    SuiteSpec parsed;
    parsed.name = field<std::string>(suite, "name", "a string");
    parsed.functions = field<std::vector<int>>(suite, "functions", "a list of whole numbers");
    parsed.dimensions =
        field<std::vector<std::size_t>>(suite, "dimensions", "a list of whole numbers");
    parsed.instances =
        field<std::vector<std::uint64_t>>(suite, "instances", "a list of whole numbers");
    spec.suite = std::move(parsed);
  }
  if (json.contains("target_precisions"))
    spec.target_precisions =
        field<std::vector<double>>(json, "target_precisions", "a list of numbers");
  if (json.contains("stop_at_final_target")) {
    if (!json.at("stop_at_final_target").is_boolean())
      throw std::invalid_argument("campaign: field 'stop_at_final_target' is " +
                                  json.at("stop_at_final_target").dump() +
                                  "; expected true or false");
    spec.stop_at_final_target = json.at("stop_at_final_target").get<bool>();
  }
  return spec;
}

}  // namespace gfo::campaign
