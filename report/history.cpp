#include <gfo/common/files.hpp>
#include <gfo/common/json_parse.hpp>
#include <gfo/common/text_table.hpp>
#include <gfo/report/history.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <gfo/campaign/analysis.hpp>
#include <gfo/campaign/statistics.hpp>
#include <gfo/report/conditions_verdict.hpp>
#include <gfo/report/gnuplot.hpp>
#include <gfo/report/value_format.hpp>

namespace gfo::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The time ratio of compare's default, for the conditions marks.
constexpr double kHistoryTimeRatio = 1.1;

std::string text_field(const nlohmann::json& machine, const char* key,
                       const std::string& fallback) {
  if (machine.is_object() && machine.contains(key) && machine.at(key).is_string())
    return machine.at(key).get<std::string>();
  return fallback;
}

// Median of wall / evaluations, divided by the per-evaluation time of the set's median
// calibration when `calibrated` (NaN without conditions).
double per_evaluation(const campaign::GroupAnalysis& group, const campaign::Conditions& conditions,
                      bool calibrated) {
  std::vector<double> values;
  for (const auto* trial : group.trials)
    if (trial->run.evaluations > 0)
      values.push_back(trial->run.wall_seconds / static_cast<double>(trial->run.evaluations));
  double value = campaign::median(values);
  if (calibrated) {
    const double calibration = campaign::summarize(conditions).calibration_seconds;
    if (!(calibration > 0)) return kNaN;
    value /= calibration / static_cast<double>(campaign::kObjectiveEvaluations);
  }
  return value;
}

bool is_time_metric(const HistoryMetric& metric) {
  return metric.kind == HistoryMetric::Kind::median_wall_seconds ||
         metric.kind == HistoryMetric::Kind::seconds_per_evaluation ||
         metric.kind == HistoryMetric::Kind::calibrated_per_evaluation;
}

// The instructions per evaluation of `workload` in the instructions.json beside `source` (a
// results.json or its folder); NaN when there is none or it lacks the workload.
double instructions_of(const std::string& source, const std::string& workload) {
  std::filesystem::path folder = source;
  if (!std::filesystem::is_directory(folder)) folder = folder.parent_path();
  const auto file = folder / "instructions.json";
  if (!std::filesystem::exists(file)) return kNaN;
  try {
    const nlohmann::json json = parse_json(read_file(file));
    for (const auto& entry : json.at("workloads"))
      if (entry.at("name") == workload) return entry.at("per_evaluation").get<double>();
  } catch (const std::exception&) {
    // an unreadable file is a gap, as a missing one
  }
  return kNaN;
}

double metric_value(const HistoryMetric& metric, const campaign::GroupAnalysis* group,
                    const campaign::Conditions& conditions) {
  if (!group) return kNaN;
  switch (metric.kind) {
    case HistoryMetric::Kind::seconds_per_evaluation:
      return per_evaluation(*group, conditions, false);
    case HistoryMetric::Kind::calibrated_per_evaluation:
      return per_evaluation(*group, conditions, true);
    case HistoryMetric::Kind::instructions:
      return kNaN;  // per set, not per group: build_history reads it
    case HistoryMetric::Kind::median_best_f:
      return group->best_f.quartiles.median;
    case HistoryMetric::Kind::median_wall_seconds:
      return group->wall_seconds.quartiles.median;
    case HistoryMetric::Kind::success_rate: {
      const campaign::TargetAnalysis* target = group->find_target(metric.target);
      return target ? target->success_rate : kNaN;
    }
  }
  return kNaN;
}

std::string short_commit(const std::string& commit) {
  return commit.size() > 10 ? commit.substr(0, 10) : commit;
}

}  // namespace

HistoryMetric HistoryMetric::parse(const std::string& text) {
  HistoryMetric metric;
  metric.name = text;
  if (text == "median_best_f") return metric;
  if (text == "median_wall_seconds") {
    metric.kind = Kind::median_wall_seconds;
    return metric;
  }
  if (text == "seconds_per_evaluation") {
    metric.kind = Kind::seconds_per_evaluation;
    return metric;
  }
  if (text == "calibrated_per_evaluation") {
    metric.kind = Kind::calibrated_per_evaluation;
    return metric;
  }
  if (text.rfind("instructions:", 0) == 0 && text.size() > 13) {
    metric.kind = Kind::instructions;
    metric.workload = text.substr(13);
    return metric;
  }
  const std::string prefix = "success_rate:";
  if (text.rfind(prefix, 0) == 0) {
    const std::string number = text.substr(prefix.size());
    double target = 0.0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), target);
    if (error == std::errc() && end == number.data() + number.size() && !number.empty() &&
        std::isfinite(target)) {
      metric.kind = Kind::success_rate;
      metric.target = target;
      return metric;
    }
  }
  throw std::invalid_argument("unknown metric '" + text +
                              "'; expected median_best_f, median_wall_seconds, "
                              "success_rate:TARGET (a target value of the campaign, e.g. "
                              "success_rate:3.15), seconds_per_evaluation, "
                              "calibrated_per_evaluation or instructions:WORKLOAD (a workload "
                              "of scripts/instruction-count.sh, e.g. "
                              "instructions:objective/robot-apr20-case1)");
}

History build_history(const std::vector<NamedResultSet>& sets, const HistoryQuery& query) {
  History history;
  history.metric = query.metric;
  std::vector<std::size_t> order(sets.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  const auto key = [&](std::size_t i) {
    return std::pair(text_field(sets[i].results.machine, "date", ""),
                     text_field(sets[i].results.machine, "gfobench_commit", "unknown"));
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });

  std::vector<std::string> all_pairs;
  for (const auto& set : sets)
    for (const auto& trial : set.results.trials) {
      const std::pair<std::string, std::string> pair{trial.problem(), trial.label};
      const std::string name = pair.first + " / " + pair.second;
      if (std::find(all_pairs.begin(), all_pairs.end(), name) == all_pairs.end())
        all_pairs.push_back(name);
      if ((query.problem && *query.problem != pair.first) ||
          (query.solver && *query.solver != pair.second))
        continue;
      if (std::find(history.series.begin(), history.series.end(), pair) == history.series.end())
        history.series.push_back(pair);
    }
  if (query.metric.kind == HistoryMetric::Kind::instructions)
    history.series = {{"instructions", query.metric.workload}};
  if (history.series.empty()) {
    std::string known;
    for (const auto& name : all_pairs)
      known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("no (problem, solver) pair matches" +
                                (query.problem ? " --problem " + *query.problem : "") +
                                (query.solver ? " --solver " + *query.solver : "") +
                                "; the result sets hold: " + (known.empty() ? "no trials" : known));
  }

  const campaign::ResultSet* previous = nullptr;
  for (std::size_t i : order) {
    const auto& set = sets[i];
    HistoryEntry entry;
    entry.source = set.source;
    entry.date = text_field(set.results.machine, "date", "");
    entry.commit = text_field(set.results.machine, "gfobench_commit", "unknown");
    const auto& machine = set.results.machine;
    entry.dirty = machine.is_object() && machine.contains("gfobench_dirty") &&
                  machine.at("gfobench_dirty").is_boolean() &&
                  machine.at("gfobench_dirty").get<bool>();
    if (entry.date.empty())
      history.notes.push_back(set.source + " has no machine.date; it is placed first");
    if (query.metric.kind == HistoryMetric::Kind::instructions) {
      entry.values.push_back(instructions_of(set.source, query.metric.workload));
    } else {
      const campaign::Analysis analysis = campaign::analyze(set.results);
      for (const auto& [problem, solver] : history.series)
        entry.values.push_back(
            metric_value(query.metric, analysis.find(problem, solver), set.results.conditions));
    }
    if (is_time_metric(query.metric) && previous != nullptr)
      entry.conditions_differences = conditions_differences(
          campaign::summarize(previous->conditions), campaign::summarize(set.results.conditions),
          kHistoryTimeRatio, ConditionsScope::whole_sets);
    previous = &set.results;
    history.entries.push_back(std::move(entry));
  }
  return history;
}

std::string format_text(const History& history) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"date", "commit", "file"};
  for (const auto& [problem, solver] : history.series)
    header.push_back(problem + " / " + solver);
  rows.push_back(header);
  for (const auto& entry : history.entries) {
    std::vector<std::string> row = {(entry.date.empty() ? "-" : entry.date) +
                                        (entry.conditions_differences.empty() ? "" : " *"),
                                    short_commit(entry.commit) + (entry.dirty ? "+dirty" : ""),
                                    entry.source};
    for (double v : entry.values)
      row.push_back(format_value(v, 6));
    rows.push_back(row);
  }
  std::string out = "metric: " + history.metric.name + "\n\n" + align_columns(rows);
  for (const auto& entry : history.entries)
    if (!entry.conditions_differences.empty()) {
      out += "* " + entry.source + ": conditions not comparable with the set before (";
      for (std::size_t i = 0; i < entry.conditions_differences.size(); ++i)
        out += (i == 0 ? "" : "; ") + entry.conditions_differences[i];
      out += "): its times are not evidence of a change\n";
    }
  for (const auto& note : history.notes)
    out += "note: " + note + "\n";
  return out;
}

void plot_history(const History& history, const std::filesystem::path& png,
                  const std::string& gnuplot) {
  const std::filesystem::path absolute = std::filesystem::absolute(png);
  if (!absolute.parent_path().empty()) std::filesystem::create_directories(absolute.parent_path());
  std::filesystem::path data = absolute, script = absolute;
  data.replace_extension(".dat");
  script.replace_extension(".gp");
  {
    std::ostringstream out;
    for (std::size_t s = 0; s < history.series.size(); ++s) {
      out << "# " << printable_text(history.series[s].first + " / " + history.series[s].second)
          << '\n';
      for (std::size_t i = 0; i < history.entries.size(); ++i)
        out << i + 1 << ' ' << gnuplot_number(history.entries[i].values[s]) << '\n';
      out << "\n\n";
    }
    write_file_atomically(data, out.str());
  }
  bool all_positive = history.metric.kind != HistoryMetric::Kind::success_rate;
  for (const auto& entry : history.entries)
    for (double v : entry.values)
      if (std::isfinite(v) && v <= 0.0) all_positive = false;
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1000,600 noenhanced font 'DejaVu Sans,10'\n"
     << "set output " << gnuplot_string(absolute.filename().string()) << "\n"
     << "set grid\nset key outside right top\nset ylabel " << gnuplot_string(history.metric.name)
     << "\nset title " << gnuplot_string("history of " + history.metric.name) << "\n"
     << "set xrange [0.5:" << history.entries.size() + 0.5 << "]\nset xtics rotate by -30 (";
  for (std::size_t i = 0; i < history.entries.size(); ++i) {
    const auto& e = history.entries[i];
    gp << (i ? ", " : "")
       << gnuplot_string((e.date.empty() ? "?" : e.date.substr(0, 10)) + " " +
                         short_commit(e.commit).substr(0, 7) + (e.dirty ? "+" : ""))
       << ' ' << i + 1;
  }
  gp << ")\n";
  if (all_positive) gp << "set logscale y\n";
  if (history.metric.kind == HistoryMetric::Kind::success_rate) gp << "set yrange [0:1.05]\n";
  gp << "plot ";
  for (std::size_t s = 0; s < history.series.size(); ++s)
    gp << (s ? ", " : "") << gnuplot_string(data.filename().string()) << " index " << s
       << " using 1:2 with linespoints lw 2 pt 7 title "
       << gnuplot_string(history.series[s].first + " / " + history.series[s].second);
  gp << "\nunset output\n";
  write_file_atomically(script, gp.str());
  run_gnuplot(script, gnuplot);
}

}  // namespace gfo::report
