// The per-(problem, solver) summary of a result set: DIR/summary.csv and the table `gfobench
// run` prints. Its numbers are those of the analysis (analysis.hpp); this file only selects
// and formats them.
//
// Rows follow the campaign's order (problem, then solver label); groups of a problem or label
// the campaign does not list get no row. Every trial counts, failed ones included: best_f
// quantiles use the best value a trial found before it failed (+inf if none), and ERT charges
// its evaluations like any unsuccessful run's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <gfo/campaign/analysis.hpp>
#include <gfo/campaign/results.hpp>

namespace gfo::campaign {

struct TargetSummary {
  double target = 0.0;
  double success_rate = 0.0;
  std::optional<double> ert;  // nullopt: no trial reached the target
};

struct SummaryRow {
  std::string problem;
  std::string solver_label;
  std::size_t trials = 0;
  std::size_t failures = 0;
  double best_f_median = 0.0;  // +inf when no trial found a feasible point
  double best_f_q1 = 0.0;
  double best_f_q3 = 0.0;
  std::vector<TargetSummary> targets;  // the campaign's targets of the problem, in order
  double wall_seconds_median = 0.0;
  double objective_share = 0.0;  // sum objective_seconds / sum wall_seconds; NaN if no time
};

// Only (problem, solver) pairs with at least one trial get a row. `analysis` is
// analyze(results); the one-argument form makes it.
std::vector<SummaryRow> summarize(const ResultSet& results, const Analysis& analysis);
std::vector<SummaryRow> summarize(const ResultSet& results);

// summary.csv: problem, solver, trials, failures, best_f_median, best_f_q1, best_f_q3, then
// per target t success_rate_t, ert_t (empty when no success), then wall_seconds_median,
// objective_share. Problems have different targets, so a column t is empty in the rows of
// problems without that target; columns are the union of targets in order of first appearance.
// Non-finite best_f values are written as "inf". Linear in the cells written (plus a log factor
// in the number of distinct targets).
std::string summary_csv(const std::vector<SummaryRow>& rows);

}  // namespace gfo::campaign
