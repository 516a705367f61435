#include <gfo/campaign/analysis.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <gfo/campaign/statistics.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/solvers/random.hpp>

#include <set>
#include <string_view>

namespace gfo::campaign {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The base of the seeds of the simulated restarts: fixed, so that a report is reproducible.
constexpr std::uint64_t kSimulatedRestartSeed = 0x5eedc0c0;

Sample sample_of(std::vector<double> values) {
  Sample sample;
  sample.quartiles = quartiles(values);
  sample.values = std::move(values);
  return sample;
}

// The targets of a group, by the contract.
std::vector<double> targets_of(const CampaignSpec& spec, const std::string& problem,
                               const Trial& first) {
  const auto listed = spec.targets.find(problem);
  if (listed != spec.targets.end() && !listed->second.empty()) return listed->second;
  std::vector<double> targets;
  targets.reserve(first.evaluations_to_target.size());
  for (const auto& hit : first.evaluations_to_target)
    targets.push_back(hit.target);
  return targets;
}

// The trial's evaluations to each of `targets`: its stored hits, by position when its list is
// the group's (the usual case, linear), otherwise by value; the trace for targets it lacks.
std::vector<std::optional<std::uint64_t>> hits_of(const Trial& trial,
                                                  const std::vector<double>& targets) {
  const auto& stored = trial.evaluations_to_target;
  std::vector<std::optional<std::uint64_t>> hits(targets.size());
  bool aligned = stored.size() == targets.size();
  for (std::size_t t = 0; aligned && t < targets.size(); ++t)
    aligned = stored[t].target == targets[t];
  if (aligned) {
    for (std::size_t t = 0; t < targets.size(); ++t)
      hits[t] = stored[t].evaluations;
    return hits;
  }
  std::map<double, std::size_t> stored_index;  // first entry of each value
  for (std::size_t i = 0; i < stored.size(); ++i)
    if (!std::isnan(stored[i].target)) stored_index.emplace(stored[i].target, i);
  std::vector<std::size_t> missing;
  std::vector<double> missing_targets;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const auto found = stored_index.find(targets[t]);
    if (found != stored_index.end()) {
      hits[t] = stored[found->second].evaluations;
    } else {
      missing.push_back(t);
      missing_targets.push_back(targets[t]);
    }
  }
  const auto from_trace = evaluations_to_reach_each(trial.run.trace, missing_targets);
  for (std::size_t k = 0; k < missing.size(); ++k)
    hits[missing[k]] = from_trace[k];
  return hits;
}

GroupAnalysis analyze_group(const CampaignSpec& spec, const std::string& problem,
                            const std::string& solver, std::vector<const Trial*> trials) {
  GroupAnalysis group;
  group.problem = problem;
  group.solver_label = solver;
  group.solver_id = trials.front()->solver_id;
  group.trials = std::move(trials);
  const std::size_t n = group.trials.size();

  std::vector<double> best(n), wall(n), cpu(n), objective(n), outside(n);
  double objective_sum = 0.0, wall_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const RunResult& run = group.trials[i]->run;
    if (run.termination == Termination::failed) ++group.failures;
    best[i] = run.best_f;
    wall[i] = run.wall_seconds;
    cpu[i] = run.cpu_seconds;
    objective[i] = run.objective_seconds;
    outside[i] = std::max(0.0, run.wall_seconds - run.objective_seconds);
    objective_sum += run.objective_seconds;
    wall_sum += run.wall_seconds;
  }
  group.best_f = sample_of(std::move(best));
  group.wall_seconds = sample_of(std::move(wall));
  group.cpu_seconds = sample_of(std::move(cpu));
  group.objective_seconds = sample_of(std::move(objective));
  group.solver_seconds = sample_of(std::move(outside));
  group.objective_share =
      wall_sum > 0.0 ? objective_sum / wall_sum : std::numeric_limits<double>::quiet_NaN();

  const std::vector<double> targets = targets_of(spec, problem, *group.trials.front());
  std::vector<std::vector<std::optional<std::uint64_t>>> hits;  // [trial][target]
  hits.reserve(n);
  for (const Trial* trial : group.trials)
    hits.push_back(hits_of(*trial, targets));

  group.targets.resize(targets.size());
  std::vector<RunToTarget> runs(n);
  std::vector<double> evaluations(n);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    TargetAnalysis& target = group.targets[t];
    target.target = targets[t];
    for (std::size_t i = 0; i < n; ++i) {
      runs[i] = {hits[i][t], group.trials[i]->run.evaluations};
      evaluations[i] = hits[i][t] ? static_cast<double>(*hits[i][t]) : kInfinity;
      target.successes += hits[i][t] ? 1 : 0;
    }
    target.evaluations = sample_of(evaluations);
    target.success_rate = success_rate(runs);
    target.ert = expected_running_time(runs);
  }
  // A NaN target equals no value, so find_target never returns it and it is left out here.
  for (std::size_t t = 0; t < targets.size(); ++t)
    if (!std::isnan(targets[t])) group.targets_by_value.push_back(t);
  std::stable_sort(group.targets_by_value.begin(), group.targets_by_value.end(),
                   [&](std::size_t a, std::size_t b) { return targets[a] < targets[b]; });
  return group;
}

}  // namespace

Quartiles quartiles(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return {quantile_of_sorted(values, 0.25), quantile_of_sorted(values, 0.5),
          quantile_of_sorted(values, 0.75)};
}

const TargetAnalysis* GroupAnalysis::find_target(double value) const {
  const auto first =
      std::partition_point(targets_by_value.begin(), targets_by_value.end(),
                           [&](std::size_t index) { return targets[index].target < value; });
  if (first == targets_by_value.end() || !(targets[*first].target == value)) return nullptr;
  return &targets[*first];
}

const GroupAnalysis* Analysis::find(const std::string& problem, const std::string& solver) const {
  const auto found = group_index.find({problem, solver});
  return found == group_index.end() ? nullptr : &groups[found->second];
}

Analysis analyze(const ResultSet& results) {
  Analysis analysis;
  std::map<std::string, std::size_t> problem_order, solver_order;
  const auto add = [](std::vector<std::string>& names, std::map<std::string, std::size_t>& order,
                      const std::string& name) {
    if (order.emplace(name, names.size()).second) names.push_back(name);
  };
  for (const auto& problem : results.campaign.problems)
    add(analysis.problems, problem_order, problem);
  for (const auto& solver : results.campaign.solvers)
    add(analysis.solvers, solver_order, solver.label);
  std::map<std::pair<std::size_t, std::size_t>, std::vector<const Trial*>> members;
  for (const auto& trial : results.trials) {
    add(analysis.problems, problem_order, trial.problem());
    add(analysis.solvers, solver_order, trial.label);
    members[{problem_order.at(trial.problem()), solver_order.at(trial.label)}].push_back(&trial);
  }
  analysis.groups.reserve(members.size());
  for (auto& [key, trials] : members) {
    const std::string& problem = analysis.problems[key.first];
    const std::string& solver = analysis.solvers[key.second];
    analysis.group_index[{problem, solver}] = analysis.groups.size();
    analysis.groups.push_back(analyze_group(results.campaign, problem, solver, std::move(trials)));
  }
  return analysis;
}

const std::vector<BbobFunctionGroup>& bbob_function_groups() {
  static const std::vector<BbobFunctionGroup> groups = {
      {"separable", "separable (f1-f5)", {1, 2, 3, 4, 5}},
      {"moderate", "low or moderate conditioning (f6-f9)", {6, 7, 8, 9}},
      {"ill-conditioned", "high conditioning and unimodal (f10-f14)", {10, 11, 12, 13, 14}},
      {"multimodal", "multi-modal, adequate global structure (f15-f19)", {15, 16, 17, 18, 19}},
      {"weakly-structured", "multi-modal, weak global structure (f20-f24)", {20, 21, 22, 23, 24}},
  };
  return groups;
}

const std::vector<BbobRuntimes>* BbobAnalysis::find(const std::string& solver, int function,
                                                    std::size_t dimension) const {
  const auto found = samples.find({solver, function, dimension});
  return found == samples.end() ? nullptr : &found->second;
}

std::vector<double> BbobAnalysis::simulated_runtimes(const std::string& solver, int function,
                                                     std::size_t dimension,
                                                     std::size_t precision) const {
  const auto* sample = find(solver, function, dimension);
  if (sample == nullptr || precision >= sample->size()) return {};
  const BbobRuntimes& runtimes = (*sample)[precision];
  const std::size_t trials = runtimes.evaluations.size();
  if (trials == 0) return {};
  const std::size_t count = (kSimulatedRuntimes + trials - 1) / trials * trials;
  if (runtimes.successes == 0) return std::vector<double>(count, kInfinity);
  Rng rng(derive_seed(derive_seed(derive_seed(derive_seed(kSimulatedRestartSeed, solver),
                                              static_cast<std::uint64_t>(function)),
                                  dimension),
                      precision));
  std::vector<double> simulated(count);
  for (std::size_t s = 0; s < count; ++s) {
    double sum = 0.0;
    std::size_t trial = s % trials;
    while (!std::isfinite(runtimes.evaluations[trial])) {
      sum += runtimes.spent[trial];
      trial = static_cast<std::size_t>(rng.below(trials));
    }
    simulated[s] = sum + runtimes.evaluations[trial];
  }
  std::sort(simulated.begin(), simulated.end());
  return simulated;
}

std::vector<double> BbobAnalysis::runtime_ecdf(
    const std::string& solver, std::size_t dimension, const std::vector<int>& functions,
    const std::vector<double>& evaluations_per_dimension) const {
  std::vector<double> sums(evaluations_per_dimension.size(), 0.0);
  std::size_t pairs = 0;
  const double d = static_cast<double>(dimension);
  for (const int function : functions) {
    const auto* sample = find(solver, function, dimension);
    if (sample == nullptr) continue;
    for (std::size_t precision = 0; precision < sample->size(); ++precision) {
      const std::vector<double> sorted = simulated_runtimes(solver, function, dimension, precision);
      if (sorted.empty()) continue;
      const double n = static_cast<double>(sorted.size());
      for (std::size_t i = 0; i < evaluations_per_dimension.size(); ++i) {
        const double budget = evaluations_per_dimension[i] * d;
        const auto solved = std::upper_bound(sorted.begin(), sorted.end(), budget) - sorted.begin();
        sums[i] += static_cast<double>(solved) / n;
      }
      ++pairs;
    }
  }
  for (double& sum : sums)
    sum = pairs == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(pairs);
  return sums;
}

std::optional<BbobAnalysis> analyze_bbob(const ResultSet& results, const Analysis& analysis) {
  const auto& precisions = results.campaign.target_precisions;
  if (precisions.empty()) return std::nullopt;
  BbobAnalysis bbob;
  bbob.precisions = precisions;
  std::set<int> functions;
  std::set<std::size_t> dimensions;
  std::set<std::string> solvers;
  // Per (solver, function, dimension): the trials' runs to each precision, in analysis order.
  std::map<std::tuple<std::string, int, std::size_t>, std::vector<std::vector<RunToTarget>>> runs;
  for (const GroupAnalysis& group : analysis.groups) {
    const auto key = suite_problem_key(group.problem, "bbob");
    if (!key || group.targets.size() != precisions.size()) continue;
    functions.insert(key->suite->function);
    dimensions.insert(key->dimension);
    solvers.insert(group.solver_label);
    auto& sample = runs[{group.solver_label, key->suite->function, key->dimension}];
    sample.resize(precisions.size());
    for (std::size_t t = 0; t < precisions.size(); ++t) {
      const TargetAnalysis& target = group.targets[t];
      for (std::size_t i = 0; i < group.trials.size(); ++i) {
        const double hit = target.evaluations.values[i];
        RunToTarget run;
        if (std::isfinite(hit)) run.evaluations_to_target = static_cast<std::uint64_t>(hit);
        run.evaluations = group.trials[i]->run.evaluations;
        sample[t].push_back(run);
      }
    }
  }
  if (runs.empty()) return std::nullopt;
  bbob.functions.assign(functions.begin(), functions.end());
  bbob.dimensions.assign(dimensions.begin(), dimensions.end());
  for (const auto& solver : analysis.solvers)
    if (solvers.count(solver)) bbob.solvers.push_back(solver);
  for (const auto& [key, per_precision] : runs) {
    auto& out = bbob.samples[key];
    out.resize(per_precision.size());
    for (std::size_t t = 0; t < per_precision.size(); ++t) {
      for (const RunToTarget& run : per_precision[t]) {
        out[t].evaluations.push_back(run.evaluations_to_target
                                         ? static_cast<double>(*run.evaluations_to_target)
                                         : kInfinity);
        out[t].spent.push_back(static_cast<double>(run.evaluations));
        out[t].successes += run.evaluations_to_target ? 1 : 0;
      }
      out[t].ert = expected_running_time(per_precision[t]);
    }
  }
  return bbob;
}

}  // namespace gfo::campaign
