// `gfobench history`: one metric of (problem, solver) pairs across a series of result sets,
// ordered by the date and commit of their machine block, so that a slow drift shows up that no
// single compare would flag.
//
// Contract:
// - Metrics: median_best_f, median_wall_seconds, success_rate:TARGET (the share of trials whose
//   best value reached TARGET, read from evaluations_to_target; undefined when the set has no
//   such target for the problem); for a series from one shared machine, seconds_per_evaluation
//   (the median over trials of wall_seconds / evaluations), calibrated_per_evaluation (the same
//   divided by the per-evaluation time of the set's median calibration, campaign/conditions.hpp:
//   the time in evaluations of the reference objective, which a slower or busier machine
//   changes far less; undefined without conditions), and instructions:WORKLOAD (the
//   instructions per evaluation of that workload in an instructions.json, written by
//   scripts/instruction-count.sh, beside the set's results.json; one series, whatever the
//   filters; undefined without the file).
// - Time metrics mark a set whose conditions are not comparable with those of the set before it
//   (report/conditions_verdict.hpp, as compare judges whole sets): its values are not evidence
//   of a change in the code, and the table says why.
// - Result sets are ordered by (machine.date, machine.gfobench_commit), ISO 8601 dates sorting
//   as text; a set without a date sorts first and gets a note. Equal keys keep the given order.
// - Series are the (problem, solver label) pairs that pass the filters, in order of first
//   appearance; a pair missing from a set has value NaN there (a gap, not a zero).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gfo/campaign/results.hpp>

namespace gfo::report {

struct HistoryMetric {
  enum class Kind {
    median_best_f,
    median_wall_seconds,
    success_rate,
    seconds_per_evaluation,
    calibrated_per_evaluation,
    instructions
  };
  Kind kind = Kind::median_best_f;
  double target = 0.0;   // success_rate only
  std::string workload;  // instructions only
  std::string name;      // as given

  // Throws std::invalid_argument naming the text and the metrics known.
  static HistoryMetric parse(const std::string& text);
};

struct HistoryQuery {
  std::optional<std::string> problem;  // all problems when absent
  std::optional<std::string> solver;   // all solver labels when absent
  HistoryMetric metric;
};

struct HistoryEntry {
  std::string source;
  std::string date;            // machine.date, "" when missing
  std::string commit;          // machine.gfobench_commit, "unknown" when missing
  bool dirty = false;          // machine.gfobench_dirty
  std::vector<double> values;  // one per series
  // Time metrics: why this set's conditions are not comparable with the set's before it.
  std::vector<std::string> conditions_differences;
};

struct History {
  HistoryMetric metric;
  std::vector<std::pair<std::string, std::string>> series;  // (problem, solver label)
  std::vector<HistoryEntry> entries;                        // in (date, commit) order
  std::vector<std::string> notes;
};

struct NamedResultSet {
  std::string source;
  campaign::ResultSet results;
};

// Throws std::invalid_argument when no pair passes the filters (naming the pairs there are).
History build_history(const std::vector<NamedResultSet>& sets, const HistoryQuery& query);

std::string format_text(const History& history);

// Writes png (with .gp and .dat beside it) through gnuplot: one line per series against the
// result sets in order, labelled by date and commit.
void plot_history(const History& history, const std::filesystem::path& png,
                  const std::string& gnuplot = "gnuplot");

}  // namespace gfo::report
