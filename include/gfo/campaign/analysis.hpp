// The one analysis of a result set: per (problem, solver label) group, every statistic that
// summary.csv, the table of `gfobench run`, compare, report and history show. Those outputs
// format it; none of them computes a statistic of its own, so their numbers always agree.
//
// Contract:
// - Order: problems as the campaign lists them, then problems that only trials name, in order
//   of first appearance; solver labels likewise. Groups are the (problem, label) pairs with at
//   least one trial, problem-major in that order. A group's trials keep the result set's order,
//   and every sum (ERT's, the objective share's) is taken in that order.
// - A group's targets: the campaign's targets for its problem when the campaign lists any,
//   otherwise those of its first trial's evaluations_to_target.
// - Evaluations to a target are those stored in each trial's evaluations_to_target (computed
//   from the trace when the result set is built, and read back with it); a trial that does not
//   list one of its group's targets gets it from its trace, once, here.
// - Definitions (statistics.hpp): quartiles are type 7 of Hyndman and Fan, +infinity sorting
//   last; success_rate = successes / trials; ERT is COCO's: the evaluations of every trial until
//   it reached the target or, when it never did, until it ended, divided by the successes.
//   Every trial counts, failed ones included, with the best value found before failing.
// - Cost: O(n log n) in the size of the result set (trials x targets + trace points); no
//   lookup scans a list.
// - An Analysis points into the ResultSet it was made from, which must outlive it.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gfo/campaign/results.hpp>

namespace gfo::campaign {

struct Quartiles {
  double q1 = std::numeric_limits<double>::quiet_NaN();
  double median = std::numeric_limits<double>::quiet_NaN();
  double q3 = std::numeric_limits<double>::quiet_NaN();
};

// quantile(values, 0.25 / 0.5 / 0.75) of statistics.hpp, with one sort.
Quartiles quartiles(std::vector<double> values);

// One number per trial of a group (in the group's order) and its quartiles.
struct Sample {
  std::vector<double> values;
  Quartiles quartiles;
};

struct TargetAnalysis {
  double target = 0.0;
  // Per trial, the first evaluation at which best_f <= target; +infinity when never (worse
  // than any hit, as compare ranks it).
  Sample evaluations;
  std::size_t successes = 0;
  double success_rate = 0.0;  // successes / trials
  std::optional<double> ert;  // nullopt: no trial reached the target
};

struct GroupAnalysis {
  std::string problem;
  std::string solver_label;
  std::string solver_id;  // of the first trial
  std::vector<const Trial*> trials;
  std::size_t failures = 0;  // trials that ended with Termination::failed
  Sample best_f;             // +infinity for a trial without a feasible point
  Sample wall_seconds;
  Sample cpu_seconds;
  Sample objective_seconds;
  Sample solver_seconds;  // max(0, wall - objective): the time outside the objective
  // Sum of objective_seconds / sum of wall_seconds; NaN when no wall time was measured.
  double objective_share = std::numeric_limits<double>::quiet_NaN();
  std::vector<TargetAnalysis> targets;  // in the order of the group's targets

  // The first target of that value (== comparison, so never a NaN one), or nullptr.
  const TargetAnalysis* find_target(double target) const;

  // Indices of the targets but NaN ones by ascending value, ties in their order: what
  // find_target searches.
  std::vector<std::size_t> targets_by_value;
};

struct Analysis {
  std::vector<std::string> problems;
  std::vector<std::string> solvers;  // labels
  std::vector<GroupAnalysis> groups;

  // The group of (problem, solver label), or nullptr when it has no trial.
  const GroupAnalysis* find(const std::string& problem, const std::string& solver) const;

  std::map<std::pair<std::string, std::string>, std::size_t> group_index;  // into groups
};

Analysis analyze(const ResultSet& results);

// COCO's view of a result set on BBOB problems with relative targets (campaign_file.hpp:
// a [suite] or "bbob-fF-D[:instance=K]" ids, and targets = "bbob" or relative_targets).
//
// Definitions (Hansen et al., "COCO: Performance Assessment", arXiv:1605.03560; cocopp):
// - A problem of COCO is (function, dimension); its instances are pooled, so a sample is every
//   trial of a solver on every instance of the function in that dimension, instance by
//   instance in the analysis's order, each instance's trials in theirs.
// - A trial's runtime to precision Δf: the first evaluation at which best f <= f_opt + Δf (the
//   campaign's absolute target for it), +infinity when never.
// - ERT(Δf) = (sum over every trial of its evaluations until it reached f_opt + Δf or, when it
//   never did, all its evaluations) / (number of trials that reached it); none when no trial
//   did (statistics.hpp's expected_running_time, summed in the sample's order).
// - Simulated restarts (cocopp's evals_with_simulated_restarts): a trial that never reached f_opt
//   + Δf is followed by another, so that every pair with a success has a runtime for each of
//   S = the smallest multiple of N >= kSimulatedRuntimes samples, N the pair's trials. Sample s
//   starts with trial s mod N (every trial begins S / N samples); while the trial drawn never
//   reached the target, all its evaluations are added and another trial is drawn, uniformly
//   among the N; the runtime of the first successful trial drawn ends the sum. Their mean
//   estimates the ERT. The draws come from a generator seeded by the solver, function,
//   dimension and precision, so that the samples do not depend on the order of the calls. A
//   pair without a success has no finite simulated runtime.
// - The runtime ECDF over a set of functions in dimension D at x evaluations per variable: the
//   mean, over every (function, Δf) pair of the set, of the share of the pair's simulated
//   runtimes that are <= x * D. Each pair weighs the same whatever its number of trials. When
//   every trial ran the whole budget, the ECDF at budgets up to it is the plain share of trials
//   that reached the target by then; beyond it, the restarts carry the curve on.
// - Function groups, COCO's: separable f1-f5, low or moderate conditioning f6-f9, high
//   conditioning and unimodal f10-f14, multi-modal with adequate global structure f15-f19,
//   multi-modal with weak global structure f20-f24.

struct BbobFunctionGroup {
  std::string name;   // "separable", ...
  std::string title;  // "separable (f1-f5)"
  std::vector<int> functions;
};
const std::vector<BbobFunctionGroup>& bbob_function_groups();

// One (solver, function, dimension) sample at one precision.
struct BbobRuntimes {
  std::vector<double> evaluations;  // per trial, +infinity when never reached
  std::vector<double> spent;        // per trial, all the evaluations it used
  std::size_t successes = 0;
  std::optional<double> ert;
};

// The number of simulated runtimes per (function, Δf) pair, rounded up to a multiple of its
// trials (cocopp's default sample size).
inline constexpr std::size_t kSimulatedRuntimes = 1000;

struct BbobAnalysis {
  std::vector<double> precisions;       // Δf, descending (the campaign's target_precisions)
  std::vector<std::string> solvers;     // labels, in the analysis's order
  std::vector<int> functions;           // ascending
  std::vector<std::size_t> dimensions;  // ascending
  // Per (solver, function, dimension): one BbobRuntimes per precision.
  std::map<std::tuple<std::string, int, std::size_t>, std::vector<BbobRuntimes>> samples;

  // nullptr when the solver has no trial on that function in that dimension.
  const std::vector<BbobRuntimes>* find(const std::string& solver, int function,
                                        std::size_t dimension) const;

  // The simulated runtimes (see the definitions) of `solver` on `function` in `dimension` to
  // precisions[precision], ascending; all +infinity when no trial reached it, empty when the
  // solver has no trial there.
  std::vector<double> simulated_runtimes(const std::string& solver, int function,
                                         std::size_t dimension, std::size_t precision) const;

  // The runtime ECDF (see the definitions) of `solver` over `functions` in `dimension` at each
  // of `evaluations_per_dimension`; functions without trials are left out, and every value is
  // NaN when none has any.
  std::vector<double> runtime_ecdf(const std::string& solver, std::size_t dimension,
                                   const std::vector<int>& functions,
                                   const std::vector<double>& evaluations_per_dimension) const;
};

// nullopt unless the campaign has relative targets (target_precisions) and at least one of its
// groups is on a BBOB problem; groups on other problems are left out.
std::optional<BbobAnalysis> analyze_bbob(const ResultSet& results, const Analysis& analysis);

}  // namespace gfo::campaign
