// Regression tracking: two result sets of the same experiment (BASE, NEW) compared per
// (problem, solver label), for `gfobench compare`.
//
// Contract:
// - Each (problem, solver label) group of each set is taken from the analysis of the set
//   (gfo/campaign/analysis.hpp): its per-trial values, medians and targets are the ones
//   summary.csv and the report show.
// - Measures, lower is better for all: best_f, evaluations to each target the two sets share
//   (an unsolved trial counts +infinity, worse than any solved one), wall_seconds,
//   cpu_seconds, objective_seconds and solver_seconds = wall - objective, all per trial.
// - Ties: values within the relative tie_tolerance (default 1e-12) of each other tie in the
//   rank test (mann_whitney.hpp). A measure is "identical" when BASE's and NEW's values, each
//   sorted, tie one by one, or when every value of both ties (a constant measure): its p is 1,
//   it is never a shift, and it needs no power (below).
// - Machines: the two sets' "machine" objects are compared on cpu_model, cores, os, compiler,
//   compiler_flags, build_type and libraries (a field missing on one side differs). When any
//   differs, time measures are "not comparable": shown, but neither tested nor a regression,
//   unless compare_times_across_machines is set. Quality measures are always compared.
// - Conditions (campaign/conditions.hpp, report/conditions_verdict.hpp): both sets' recorded
//   conditions are summarised side by side. When the sets as a whole, or a pair's own blocks
//   (those its trials started in), were measured under different conditions, that pair's time
//   measures are "not comparable" with the reason: shown, neither tested nor a regression,
//   unless compare_times_across_conditions is set.
// - Each comparable measure gets a two-sided Mann-Whitney U test of NEW against BASE; the
//   p-values of every comparable measure, identical ones included, form one family of k
//   tests, corrected by Holm (the family is fixed by the measures and machines, not by values).
// - Power: a measure of n BASE and m NEW trials can only be significant when
//   k * minimum_p_value(m, n) <= alpha (Holm's first step on the smallest p possible). A
//   tested measure, not identical, where it cannot is "underpowered"; a comparison with an
//   underpowered measure and no regression is inconclusive (exit status 3 of `gfobench compare`),
//   not clean.
// - A regression is a quality measure (best_f, evaluations to a target) that is worse in NEW
//   with corrected p <= alpha, a time measure whose ratio median(NEW) / median(BASE) exceeds
//   time_ratio with corrected p <= alpha and whose calibration-normalised ratio (the ratio
//   divided by that of the median objective calibrations of the blocks the pair's trials
//   started in, the sets' where there are none) exceeds it too, or a pair whose NEW
//   trials fail more: a trial that succeeded in BASE (not failed, a feasible point) failing or
//   finding no feasible point with the same seed in NEW, or more such trials in NEW than in BASE,
//   whatever the p-values.
// - Trials are matched by (problem, solver label, seed); a matched trial is identical when
//   best_f, best_x, evaluations and trace are equal bit for bit: all identical means the code
//   change did not touch the solver's path, whatever the timing says.
// - Bad input throws CompareInputError naming what is wrong: no (problem, solver) pair in
//   common, or different budgets (evaluations are not comparable then; nothing is guessed).
//   A solver whose id or options differ between the sets is compared all the same, and said so.
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <gfo/campaign/results.hpp>
#include <gfo/report/mann_whitney.hpp>

namespace gfo::report {

struct CompareOptions {
  double alpha = 0.05;           // family-wise error rate, after Holm's correction
  double time_ratio = 1.1;       // median(NEW) / median(BASE) above which slower time regresses
  double tie_tolerance = 1e-12;  // relative; values this close tie in the rank tests
  bool compare_times_across_machines = false;  // test times even when the machines differ
  // test times even when their conditions (load, calibration) differ or are unknown
  bool compare_times_across_conditions = false;

  // Throws std::invalid_argument naming the bad field and value.
  void validate() const;
};

struct CompareInputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class MeasureKind { quality, time };
enum class Change { same, better, worse };  // NEW relative to BASE

struct MeasureComparison {
  std::string measure;  // "best_f", "evals_to_3.15", "wall_seconds", ...
  MeasureKind kind = MeasureKind::quality;
  std::vector<double> base_values, new_values;  // per trial, +infinity for unsolved
  double base_median = 0.0, new_median = 0.0;
  double ratio = 0.0;  // new_median / base_median; NaN when undefined (0/0, inf/inf)
  // Time measures: ratio over the ratio of the pair's blocks' median calibrations; NaN
  // without conditions.
  double normalised_ratio = std::numeric_limits<double>::quiet_NaN();
  MannWhitneyResult test;
  bool identical = false;      // no difference up to ties (see the contract): p = 1
  bool comparable = true;      // false: a time measured on other machines or conditions
  std::string not_comparable;  // why not: "other machine" or "other conditions"
  bool tested = false;         // in Holm's family: comparable
  double minimum_p = 1.0;      // minimum_p_value(new trials, base trials)
  bool underpowered = false;   // tested, not identical, and family size * minimum_p > alpha
  double p_adjusted = 1.0;     // Holm over every tested measure of the comparison
  Change change = Change::same;
  bool significant = false;  // p_adjusted <= alpha
  bool regression = false;
};

struct PairComparison {
  std::string problem;
  std::string solver_label;
  std::string base_solver_id, new_solver_id;
  ParameterMap base_options, new_options;
  bool options_differ = false;  // id or options
  std::size_t base_trials = 0, new_trials = 0;
  std::size_t matched_trials = 0;    // same seed in both
  std::size_t identical_trials = 0;  // matched and bit-identical
  // Trials that failed (Termination::failed) or found no feasible point.
  std::size_t base_failures = 0, new_failures = 0;
  std::vector<std::uint64_t> newly_failed_seeds;  // matched: succeeded in BASE, failed in NEW
  bool failure_regression = false;  // newly failed seeds, or more failures than in BASE
  std::vector<MeasureComparison> measures;
  // The conditions of the blocks this pair's trials started in, and why its times are not
  // comparable (empty: they are, or the whole sets' conditions already say not).
  campaign::ConditionsSummary base_conditions, new_conditions;
  std::vector<std::string> conditions_differences;

  bool regression() const;
  bool identical() const;  // every quality measure identical
};

struct Comparison {
  std::string base_source, new_source;
  CompareOptions options;
  std::uint64_t budget = 0;
  std::size_t tests = 0;  // the family size of Holm's correction
  // "field: BASE value, NEW value" for each machine field that differs; empty: same machine.
  std::vector<std::string> machine_differences;
  bool times_compared = true;  // same machine, or compare_times_across_machines
  // Both sets' conditions as a whole, and why their times are not comparable (empty: they are).
  campaign::ConditionsSummary base_conditions, new_conditions;
  std::vector<std::string> conditions_differences;
  bool conditions_compared = true;  // same conditions, or compare_times_across_conditions
  std::vector<PairComparison> pairs;
  std::vector<std::string> notes;  // what was left out and why
  // "problem / solver" of each pair with trials in BASE and none in NEW: coverage lost, which
  // no test can clear.
  std::vector<std::string> missing_pairs;

  std::size_t regressions() const;   // regressing measures and failure regressions
  std::size_t underpowered() const;  // tested measures that cannot reach significance
  // No regression, but an underpowered measure or a pair of BASE missing from NEW: "no
  // regression" cannot be concluded.
  bool inconclusive() const;
};

// The exit statuses of `gfobench compare` (its --help and the README list them).
inline constexpr int kCompareNoRegression = 0;
inline constexpr int kCompareRegression = 1;
inline constexpr int kCompareBadInput = 2;
inline constexpr int kCompareInconclusive = 3;
int exit_status(const Comparison& comparison);  // 1, else 3, else 0

Comparison compare_results(const campaign::ResultSet& base, const campaign::ResultSet& next,
                           const CompareOptions& options, std::string base_source = "BASE",
                           std::string new_source = "NEW");

// The terminal table, the Markdown report and the JSON object of `gfobench compare`.
std::string format_text(const Comparison& comparison);
std::string format_markdown(const Comparison& comparison);
nlohmann::json to_json(const Comparison& comparison);

}  // namespace gfo::report
