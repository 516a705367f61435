#include <gfo/campaign/merge.hpp>

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <gfo/problems/registry.hpp>

namespace gfo::campaign {

namespace {

using TrialCoordinates = std::tuple<std::string, std::string, std::uint64_t>;

std::string short_text(const nlohmann::json& value) {
  if (value.is_null()) return "absent";
  std::string text = value.dump();
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

// What decides a trial's result and is not one of its coordinates.
nlohmann::json experiment(const CampaignSpec& spec) {
  nlohmann::json json = identity_json(spec);
  // The suite only says where the problems came from; with a budget per dimension, "budget" is
  // that of the largest problem of the set, so parts of other dimensions differ in it, and the
  // budgets are compared per dimension instead (COCO's splits give 20-D a budget of its own).
  for (const char* coordinate : {"name", "problems", "solvers", "repetitions", "targets", "suite"})
    json.erase(coordinate);
  if (json.contains("budget_per_dimension") || json.contains("budget_by_dimension")) {
    json.erase("budget");
    json.erase("budget_per_dimension");
    json.erase("budget_by_dimension");
    json["budgets"] = "per dimension";
  }
  return json;
}

// The dimension of a problem id: its key's when scalable, else its outline's; nullopt for an
// id this build cannot read.
std::optional<std::size_t> dimension_of(const std::string& id) {
  if (const auto key = known_problem_key(id); key && key->dimension != 0) return key->dimension;
  try {
    return outline_problem(id).dimension;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The trial as JSON without timings and where it ran, each field dumped (dump compares NaN,
// written as null, equal to itself, which nlohmann's == does not).
std::map<std::string, std::string> untimed_fields(const Trial& trial) {
  std::map<std::string, std::string> fields;
  const nlohmann::json json = to_json(trial);
  for (const auto& [key, value] : json.items())
    if (key != "wall_seconds" && key != "cpu_seconds" && key != "objective_seconds" &&
        key != "host" && key != "rank" && key != "block")
      fields[key] = value.dump();
  return fields;
}

std::optional<std::string> first_difference(const Trial& a, const Trial& b) {
  const auto left = untimed_fields(a), right = untimed_fields(b);
  for (const auto& [key, value] : left) {
    const auto found = right.find(key);
    if (found == right.end() || found->second != value) return key;
  }
  for (const auto& [key, value] : right)
    if (!left.count(key)) return key;
  return std::nullopt;
}

std::string trial_name(const TrialCoordinates& key) {
  return std::get<1>(key) + " on " + std::get<0>(key) + ", repetition " +
         std::to_string(std::get<2>(key));
}

// a < b with runs of digits compared as numbers: "part2" before "part10".
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t end_a = i, end_b = j;
      while (end_a < a.size() && digit(a[end_a]))
        ++end_a;
      while (end_b < b.size() && digit(b[end_b]))
        ++end_b;
      std::size_t start_a = i, start_b = j;  // without leading zeros
      while (start_a + 1 < end_a && a[start_a] == '0')
        ++start_a;
      while (start_b + 1 < end_b && b[start_b] == '0')
        ++start_b;
      if (end_a - start_a != end_b - start_b) return end_a - start_a < end_b - start_b;
      const int order = a.compare(start_a, end_a - start_a, b, start_b, end_b - start_b);
      if (order != 0) return order < 0;
      i = end_a;
      j = end_b;
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;  // equal up to leading zeros
}

// The fields of "machine" that say which build wrote a set, compared when a set has no
// executable_fingerprint (written by hand, or by an older gfobench).
constexpr const char* kBuildFields[] = {"compiler", "compiler_flags", "build_type",
                                        "gfobench_commit", "gfobench_dirty"};

nlohmann::json machine_field(const ResultSet& set, const char* field) {
  return set.machine.is_object() ? set.machine.value(field, nlohmann::json()) : nlohmann::json();
}

// The host a set's "machine" describes, in the form of "machines" (machine.hpp's
// host_description), for sets written without "machines".
nlohmann::json host_of_machine(const nlohmann::json& machine) {
  nlohmann::json host = nlohmann::json::object();
  if (!machine.is_object()) return host;
  for (const char* field : {"host", "cpu_model", "cores", "memory_bytes", "os", "kernel"})
    if (machine.contains(field)) host[field] = machine.at(field);
  return host;
}

using Sets = std::vector<std::reference_wrapper<const NamedResults>>;

// The parts in a fixed order whatever the order given: by campaign name, then source, each in
// natural order, so that a campaign split in order into part1, part2, ... merges to the order
// of one run of the whole.
Sets in_merge_order(const std::vector<NamedResults>& given) {
  Sets sets(given.begin(), given.end());
  std::stable_sort(sets.begin(), sets.end(), [](const NamedResults& a, const NamedResults& b) {
    if (a.results.campaign.name != b.results.campaign.name)
      return natural_less(a.results.campaign.name, b.results.campaign.name);
    return natural_less(a.source, b.source);
  });
  return sets;
}

std::invalid_argument not_one_experiment(const std::string& source, const std::string& what,
                                         const nlohmann::json& theirs, const nlohmann::json& ours,
                                         const std::string& their_source) {
  return std::invalid_argument("cannot merge " + source + " with " + their_source + ": " + what +
                               " differs (" + short_text(ours) + " against " + short_text(theirs) +
                               "); they are not one experiment");
}

nlohmann::json fingerprint(const ResultSet& set) {
  return set.machine.is_object() ? set.machine.value("executable_fingerprint", nlohmann::json())
                                 : nlohmann::json();
}

// Refuses a part that is not the first's experiment or that another build wrote.
void check_same_experiment(const NamedResults& part, const NamedResults& first) {
  const nlohmann::json reference = experiment(first.results.campaign);
  const nlohmann::json mine = experiment(part.results.campaign);
  for (const auto& [key, value] : reference.items())
    if (!mine.contains(key) || mine.at(key) != value)
      throw not_one_experiment(part.source, "campaign field '" + key + "'", value,
                               mine.contains(key) ? mine.at(key) : nlohmann::json(), first.source);
  for (const auto& [key, value] : mine.items())
    if (!reference.contains(key))
      throw not_one_experiment(part.source, "campaign field '" + key + "'", nullptr, value,
                               first.source);
  const auto build = fingerprint(part.results), first_build = fingerprint(first.results);
  if (build.is_string() && first_build.is_string()) {
    if (build != first_build)
      throw not_one_experiment(part.source, "the build (machine.executable_fingerprint)",
                               first_build, build, first.source);
    return;
  }
  for (const char* field : kBuildFields)
    if (machine_field(part.results, field) != machine_field(first.results, field))
      throw not_one_experiment(part.source, std::string("the build (machine.") + field + ")",
                               machine_field(first.results, field),
                               machine_field(part.results, field), first.source);
}

// A suite split into parts is the suite of the union, when every part is of one suite and the
// parts cover it all; nullopt otherwise.
std::optional<SuiteSpec> suite_of_parts(const Sets& sets,
                                        const std::vector<std::string>& problems) {
  SuiteSpec suite;
  for (const NamedResults& set : sets) {
    const auto& part = set.results.campaign.suite;
    if (!part || (!suite.name.empty() && part->name != suite.name)) return std::nullopt;
    suite.name = part->name;
    auto join = [](auto& into, const auto& from) {
      into.insert(into.end(), from.begin(), from.end());
      std::sort(into.begin(), into.end());
      into.erase(std::unique(into.begin(), into.end()), into.end());
    };
    join(suite.functions, part->functions);
    join(suite.dimensions, part->dimensions);
    join(suite.instances, part->instances);
  }
  auto sorted_ids = suite.problem_ids(), sorted_problems = problems;
  std::sort(sorted_ids.begin(), sorted_ids.end());
  std::sort(sorted_problems.begin(), sorted_problems.end());
  if (sorted_ids != sorted_problems) return std::nullopt;
  return suite;
}

// The merge of the parts, added one by one in merge order, the first among them.
class Merge {
 public:
  explicit Merge(const NamedResults& first) : first_(first) {
    merged_.machine = first.results.machine;
    merged_.campaign = first.results.campaign;
    CampaignSpec& campaign = merged_.campaign;
    campaign.problems.clear();
    campaign.solvers.clear();
    campaign.repetitions.clear();
    campaign.targets.clear();
    campaign.file = "merged:";
  }

  void add(const NamedResults& part) {
    add_conditions(part);
    merged_.campaign.file += " " + part.source;
    check_same_experiment(part, first_);
    add_dimension_budgets(part);
    add_coordinates(part);
    add_trials(part);
    add_hosts(part.results);
  }

  ResultSet finish(const Sets& sets) {
    CampaignSpec& campaign = merged_.campaign;
    // The problems take the suite's order (dimension, function, instance), as in a whole run.
    campaign.suite = suite_of_parts(sets, campaign.problems);
    if (campaign.suite) campaign.problems = campaign.suite->problem_ids();
    for (const NamedResults& set : sets)
      campaign.budget = std::max(campaign.budget, set.results.campaign.budget);
    if (!one_budget_per_dimension_) {  // parts with budgets per dimension of their own
      campaign.budget_per_dimension.reset();
      campaign.budget_by_dimension.clear();
      for (const auto& [dimension, budget] : dimension_budgets_)
        campaign.budget_by_dimension[dimension] = budget.first;
    }
    take_trials_in_order();
    return std::move(merged_);
  }

 private:
  // Each part's conditions blocks follow those of the parts before it, renumbered, and its
  // trials' blocks with them.
  void add_conditions(const NamedResults& part) {
    const Conditions& conditions = part.results.conditions;
    block_offset_[&part.source] = next_block_;
    for (ConditionsBlock block : conditions.blocks) {
      block.index += next_block_;
      merged_.conditions.blocks.push_back(block);
    }
    if (!conditions.empty()) next_block_ += conditions.blocks.back().index + 1;
  }

  // Under budgets per dimension: each dimension's trial budget, the same in every part.
  void add_dimension_budgets(const NamedResults& part) {
    const CampaignSpec& spec = part.results.campaign;
    if (!spec.budget_per_dimension && spec.budget_by_dimension.empty()) return;
    one_budget_per_dimension_ =
        one_budget_per_dimension_ && spec.budget_by_dimension.empty() &&
        spec.budget_per_dimension == first_.results.campaign.budget_per_dimension;
    for (const auto& problem : spec.problems) {
      const auto dimension = dimension_of(problem);
      if (!dimension)
        throw std::invalid_argument("cannot merge " + part.source + ": the dimension of '" +
                                    problem +
                                    "' is unknown to this build, so its budget cannot be "
                                    "checked against the other sets'");
      const std::uint64_t budget = trial_budget(spec, *dimension);
      const auto [known, added] = dimension_budgets_.try_emplace(*dimension, budget, part.source);
      if (!added && known->second.first != budget)
        throw not_one_experiment(part.source,
                                 "the budget of " + std::to_string(*dimension) + "-D trials",
                                 known->second.first, budget, known->second.second);
    }
  }

  // The part's problems, targets, solvers and repetitions, each new one in the order it comes.
  void add_coordinates(const NamedResults& part) {
    const CampaignSpec& spec = part.results.campaign;
    CampaignSpec& campaign = merged_.campaign;
    for (const auto& problem : spec.problems)
      if (std::find(campaign.problems.begin(), campaign.problems.end(), problem) ==
          campaign.problems.end())
        campaign.problems.push_back(problem);
    for (const auto& [problem, values] : spec.targets) {
      const auto known = campaign.targets.find(problem);
      if (known == campaign.targets.end()) {
        campaign.targets[problem] = values;
        target_source_[problem] = part.source;
      } else if (known->second != values) {
        throw not_one_experiment(part.source, "the targets of " + problem, known->second, values,
                                 target_source_[problem]);
      }
    }
    for (const auto& entry : spec.solvers) {
      const auto known = std::find_if(campaign.solvers.begin(), campaign.solvers.end(),
                                      [&](const SolverEntry& e) { return e.label == entry.label; });
      if (known == campaign.solvers.end()) {
        campaign.solvers.push_back(entry);
        solver_source_[entry.label] = part.source;
        continue;
      }
      const nlohmann::json theirs = {{"id", known->id}, {"options", known->options}};
      const nlohmann::json ours = {{"id", entry.id}, {"options", entry.options}};
      if (theirs != ours)
        throw not_one_experiment(part.source, "solver '" + entry.label + "'", theirs, ours,
                                 solver_source_[entry.label]);
    }
    for (const auto repetition : spec.repetitions)
      if (std::find(campaign.repetitions.begin(), campaign.repetitions.end(), repetition) ==
          campaign.repetitions.end())
        campaign.repetitions.push_back(repetition);
  }

  // Each trial once: a trial in an earlier part too must be the same there.
  void add_trials(const NamedResults& part) {
    for (const auto& trial : part.results.trials) {
      const TrialCoordinates key{trial.problem(), trial.label, trial.repetition};
      const auto [known, inserted] = trials_.try_emplace(key, &trial, &part.source);
      if (inserted) continue;
      if (const auto field = first_difference(*known->second.first, trial))
        throw std::invalid_argument("cannot merge " + part.source + " with " +
                                    *known->second.second + ": trial " + trial_name(key) +
                                    " differs in '" + *field +
                                    "' (the same trial must give the same result; were they "
                                    "run by the same build?)");
    }
  }

  void add_hosts(const ResultSet& results) {
    std::vector<nlohmann::json> hosts = results.machines;
    if (hosts.empty() && !host_of_machine(results.machine).empty())
      hosts.push_back(host_of_machine(results.machine));
    for (const auto& machine : hosts)
      if (std::find(merged_.machines.begin(), merged_.machines.end(), machine) ==
          merged_.machines.end())
        merged_.machines.push_back(machine);
  }

  // The merged campaign's trials in its fixed order; refused when some are in no part.
  void take_trials_in_order() {
    const CampaignSpec& campaign = merged_.campaign;
    std::vector<std::string> missing;
    std::size_t missing_count = 0;
    for (std::size_t i = 0; i < campaign.trial_count(); ++i) {
      const TrialKey key = trial_key(campaign, i);
      const TrialCoordinates coordinates{campaign.problems[key.problem_index],
                                         campaign.solvers[key.solver_index].label,
                                         campaign.repetitions[key.repetition_index]};
      const auto found = trials_.find(coordinates);
      if (found == trials_.end()) {
        ++missing_count;
        if (missing.size() < 3) missing.push_back(trial_name(coordinates));
        continue;
      }
      merged_.trials.push_back(*found->second.first);
      if (auto& block = merged_.trials.back().block)
        *block += block_offset_.at(found->second.second);
    }
    if (missing_count == 0) return;
    std::string list;
    for (const auto& name : missing)
      list += (list.empty() ? "" : "; ") + name;
    throw std::invalid_argument(
        "the merged campaign (" + std::to_string(campaign.problems.size()) + " problems x " +
        std::to_string(campaign.solvers.size()) + " solvers x " +
        std::to_string(campaign.repetitions.size()) + " repetitions) would lack " +
        std::to_string(missing_count) + " trials, such as " + list +
        "; merge sets that together hold every problem x solver x repetition");
  }

  const NamedResults& first_;
  ResultSet merged_;
  std::map<std::string, std::string> target_source_, solver_source_;
  // Under budgets per dimension: each dimension's trial budget and the set that gave it.
  std::map<std::size_t, std::pair<std::uint64_t, std::string>> dimension_budgets_;
  bool one_budget_per_dimension_ = true;
  std::map<TrialCoordinates, std::pair<const Trial*, const std::string*>> trials_;
  std::map<const std::string*, std::size_t> block_offset_;
  std::size_t next_block_ = 0;
};

}  // namespace

ResultSet merge_results(const std::vector<NamedResults>& given) {
  if (given.empty()) throw std::invalid_argument("merge: no result sets given");
  const Sets sets = in_merge_order(given);
  Merge merge(sets.front());
  for (const NamedResults& part : sets)
    merge.add(part);
  return merge.finish(sets);
}

}  // namespace gfo::campaign
