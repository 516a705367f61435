// The verdict of `gfobench compare-builds`: two builds run on the same trials, interleaved
// (campaign/paired_runner.hpp), their times compared trial by trial.
//
// Contract:
// - Quality: the two result sets go through compare_results (compare.hpp) with their times
//   left out; its quality and failure verdicts stand as they are, and it counts the trials that
//   are identical bit for bit (where neither the solver nor the problem changed, all of them).
// - Time, for wall_seconds, cpu_seconds, objective_seconds and solver_seconds (wall less
//   objective): per trial the log of NEW's time over OLD's (a trial with either time zero is left
//   out of that measure); the Wilcoxon signed-rank test of those logs against 0 and the
//   Hodges-Lehmann estimate with its interval (paired.hpp), reported as ratios exp(estimate),
//   [exp(lower), exp(upper)].
// - Overall: each measure over every trial of the campaign, Holm-corrected over the four; per
//   (problem, solver): each measure over the pair's trials, Holm-corrected over all pairs and
//   measures (these say where a change is; with few trials a pair cannot reach significance).
// - A time regression is a measure, overall or of a pair, with Holm-corrected p <= alpha whose
//   ratio exceeds time_ratio. "Underpowered": an overall measure whose trials cannot reach
//   significance (4 * 2 / 2^n > alpha).
// - Exit status as compare's: 1 for a quality, failure or time regression; else 3 when an
//   overall time measure is underpowered or the quality comparison is inconclusive; else 0.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <gfo/campaign/results.hpp>
#include <gfo/report/compare.hpp>
#include <gfo/report/paired.hpp>

namespace gfo::report {

struct BuildsOptions {
  double alpha = 0.05;
  double time_ratio = 1.02;  // paired ratios are precise: a 2 % slowdown is a regression
  double confidence = 0.95;  // of the intervals
  double tie_tolerance = 1e-12;
  void validate() const;
};

struct PairedMeasure {
  std::string measure;    // wall_seconds, cpu_seconds, objective_seconds, solver_seconds
  SignedRankResult test;  // of log(NEW / OLD)
  double ratio = 0.0, lower = 0.0, upper = 0.0;  // exp of the estimate and its interval
  double p_adjusted = 1.0;
  bool significant = false;
  bool regression = false;
  bool underpowered = false;  // overall measures only
};

struct PairedGroup {
  std::string problem, solver_label;
  std::vector<PairedMeasure> measures;
};

struct BuildsComparison {
  std::string old_source, new_source;
  BuildsOptions options;
  std::size_t trials = 0;
  std::size_t old_first = 0;  // trials OLD ran first (ABBA: about half)
  Comparison quality;         // compare_results with times left out
  std::size_t identical_trials = 0;
  std::vector<PairedMeasure> overall;
  std::vector<PairedGroup> pairs;

  std::size_t regressions() const;  // quality, failure and time
};

BuildsComparison compare_builds(const campaign::ResultSet& old_results,
                                const campaign::ResultSet& new_results,
                                const std::vector<bool>& old_first, const BuildsOptions& options,
                                std::string old_source, std::string new_source);
int exit_status(const BuildsComparison& comparison);

std::string format_text(const BuildsComparison& comparison);
std::string format_markdown(const BuildsComparison& comparison);
nlohmann::json to_json(const BuildsComparison& comparison);

}  // namespace gfo::report
