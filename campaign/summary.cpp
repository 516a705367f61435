#include <gfo/campaign/summary.hpp>

#include <cmath>
#include <map>

#include <gfo/common/parameters.hpp>

namespace gfo::campaign {

namespace {

std::string csv_number(double value) {
  if (std::isnan(value)) return "";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return format_real(value);
}

std::string csv_text(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace

std::vector<SummaryRow> summarize(const ResultSet& results, const Analysis& analysis) {
  std::vector<SummaryRow> rows;
  for (const auto& problem : results.campaign.problems) {
    for (const auto& solver : results.campaign.solvers) {
      const GroupAnalysis* group = analysis.find(problem, solver.label);
      if (!group) continue;
      SummaryRow row;
      row.problem = problem;
      row.solver_label = solver.label;
      row.trials = group->trials.size();
      row.failures = group->failures;
      row.best_f_median = group->best_f.quartiles.median;
      row.best_f_q1 = group->best_f.quartiles.q1;
      row.best_f_q3 = group->best_f.quartiles.q3;
      row.targets.reserve(group->targets.size());
      for (const auto& target : group->targets)
        row.targets.push_back({target.target, target.success_rate, target.ert});
      row.wall_seconds_median = group->wall_seconds.quartiles.median;
      row.objective_share = group->objective_share;
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::vector<SummaryRow> summarize(const ResultSet& results) {
  return summarize(results, analyze(results));
}

std::string summary_csv(const std::vector<SummaryRow>& rows) {
  // Columns: the distinct targets in order of first appearance; `column` maps a value to its
  // column, by == as std::map's equivalence is for numbers. A NaN target equals nothing: it
  // gets a column of its own, which no row fills.
  std::vector<double> targets;
  std::map<double, std::size_t> column;
  for (const auto& row : rows)
    for (const auto& target : row.targets)
      if (std::isnan(target.target) || column.emplace(target.target, targets.size()).second)
        targets.push_back(target.target);

  std::string csv = "problem,solver,trials,failures,best_f_median,best_f_q1,best_f_q3";
  for (const double t : targets)
    csv += ",success_rate_" + format_real(t) + ",ert_" + format_real(t);
  csv += ",wall_seconds_median,objective_share\n";
  std::vector<const TargetSummary*> cells;
  for (const auto& row : rows) {
    csv += csv_text(row.problem) + "," + csv_text(row.solver_label) + "," +
           std::to_string(row.trials) + "," + std::to_string(row.failures) + "," +
           csv_number(row.best_f_median) + "," + csv_number(row.best_f_q1) + "," +
           csv_number(row.best_f_q3);
    // The row's first entry of each target, in its column.
    cells.assign(targets.size(), nullptr);
    for (const auto& target : row.targets) {
      if (std::isnan(target.target)) continue;
      const TargetSummary*& cell = cells[column.at(target.target)];
      if (!cell) cell = &target;
    }
    for (const TargetSummary* cell : cells) {
      if (!cell) {
        csv += ",,";
      } else {
        csv += ',';
        csv += csv_number(cell->success_rate);
        csv += ',';
        if (cell->ert) csv += csv_number(*cell->ert);
      }
    }
    // Appended piece by piece: "," + a temporary string draws a false -Wrestrict from GCC 12.
    csv += ',';
    csv += csv_number(row.wall_seconds_median);
    csv += ',';
    csv += csv_number(row.objective_share);
    csv += '\n';
  }
  return csv;
}

}  // namespace gfo::campaign
