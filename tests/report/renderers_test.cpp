// compare, the HTML report's summary table and history format the analysis of a result set
// (gfo/campaign/analysis.hpp) and nothing else: on a small made-up result set their numbers
// are the analysis's, and those are the values worked by hand below.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gfo/campaign/analysis.hpp>
#include <gfo/campaign/statistics.hpp>
#include <gfo/report/compare.hpp>
#include <gfo/report/history.hpp>
#include <gfo/report/html_report.hpp>
#include <gfo/report/value_format.hpp>

namespace gfo::report {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

campaign::Trial make_trial(const std::string& label, std::vector<TracePoint> trace,
                           std::uint64_t evaluations, double wall_seconds,
                           double objective_seconds) {
  campaign::Trial trial;
  trial.run.problem = "p";
  trial.run.trace = std::move(trace);
  trial.run.best_f = trial.run.trace.back().best_f;
  trial.run.budget = 100;
  trial.run.evaluations = evaluations;
  trial.run.termination = Termination::budget_exhausted;
  trial.run.wall_seconds = wall_seconds;
  trial.run.objective_seconds = objective_seconds;
  trial.label = label;
  trial.solver_id = "mc";
  trial.repetition = 1;
  for (const double target : {5.0, 2.0, 0.5}) {
    trial.evaluations_to_target.push_back(
        {target, campaign::evaluations_to_reach(trial.run.trace, target)});
  }
  return trial;
}

// Solver s1, four trials: best values 1, 3, 9, 20 (q1 2.5, median 6, q3 11.75 by type 7);
// f <= 5 reached at 5 and 50 by two, the others spending 60 and 30 evaluations: ERT
// (5 + 50 + 60 + 30) / 2 = 72.5; f <= 2 at 20 by one: ERT (20 + 100 + 60 + 30) / 1 = 210; wall
// seconds 1, 2, 3, 4 (median 2.5). Solver s2, one trial reaching 1.5 at evaluation 7.
campaign::ResultSet hand_set() {
  campaign::ResultSet set;
  set.machine = {{"date", "2026-12-14T06:00:00Z"}, {"gfobench_commit", "abc"}};
  set.campaign.name = "hand";
  set.campaign.budget = 100;
  set.campaign.problems = {"p"};
  set.campaign.solvers = {{"s1", "mc", {}}, {"s2", "mc", {}}};
  set.campaign.repetitions = {1, 2, 3, 4};
  set.campaign.targets = {{"p", {5.0, 2.0, 0.5}}};
  set.trials = {make_trial("s1", {{1, 10.0}, {5, 4.0}, {20, 1.0}}, 100, 1.0, 0.5),
                make_trial("s1", {{1, 8.0}, {50, 3.0}}, 100, 2.0, 0.5),
                make_trial("s1", {{1, 9.0}}, 60, 3.0, 2.5),
                make_trial("s1", {{2, 20.0}}, 30, 4.0, 5.0),
                make_trial("s2", {{7, 1.5}}, 100, 2.0, 1.0)};
  set.trials[2].run.termination = Termination::failed;
  for (std::uint64_t r = 0; r < 4; ++r) {
    set.trials[r].repetition = r + 1;
    set.trials[r].run.seed = r + 1;
  }
  set.trials[4].run.seed = 9;
  return set;
}

TEST(Renderers, CompareMeasuresAreTheAnalysisSamples) {
  const campaign::ResultSet set = hand_set();
  const campaign::Analysis analysis = campaign::analyze(set);
  const Comparison c = compare_results(set, set, CompareOptions{});
  ASSERT_EQ(c.pairs.size(), 2u);
  const PairComparison& pair = c.pairs[0];
  EXPECT_EQ(pair.solver_label, "s1");
  EXPECT_EQ(pair.identical_trials, 4u);
  const campaign::GroupAnalysis& group = *analysis.find("p", "s1");
  std::vector<std::string> names;
  for (const auto& m : pair.measures)
    names.push_back(m.measure);
  EXPECT_EQ(names, (std::vector<std::string>{"best_f", "evals_to_5", "evals_to_2", "evals_to_0.5",
                                             "wall_seconds", "cpu_seconds", "objective_seconds",
                                             "solver_seconds"}));
  const std::vector<const campaign::Sample*> samples = {&group.best_f,
                                                        &group.targets[0].evaluations,
                                                        &group.targets[1].evaluations,
                                                        &group.targets[2].evaluations,
                                                        &group.wall_seconds,
                                                        &group.cpu_seconds,
                                                        &group.objective_seconds,
                                                        &group.solver_seconds};
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(pair.measures[i].base_values, samples[i]->values) << names[i];
    EXPECT_EQ(pair.measures[i].new_values, samples[i]->values) << names[i];
    EXPECT_EQ(pair.measures[i].base_median, samples[i]->quartiles.median) << names[i];
  }
  EXPECT_DOUBLE_EQ(pair.measures[0].base_median, 6.0);
  EXPECT_EQ(pair.measures[1].base_values, (std::vector<double>{5, 50, kInf, kInf}));
  EXPECT_DOUBLE_EQ(pair.measures[2].new_median, kInf);  // 20, inf, inf, inf

  // The three formats print those medians.
  const nlohmann::json json = to_json(c);
  EXPECT_DOUBLE_EQ(json["pairs"][0]["measures"][0]["base_median"].get<double>(), 6.0);
  EXPECT_TRUE(json["pairs"][0]["measures"][1]["base_median"].is_null());  // inf
  EXPECT_DOUBLE_EQ(json["pairs"][0]["measures"][4]["new_median"].get<double>(), 2.5);
  const std::string markdown = format_markdown(c);
  EXPECT_NE(markdown.find("| best_f | 6 | 6 | 1 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| wall_seconds | 2.5 | 2.5 | 1 |"), std::string::npos) << markdown;
  const std::string text = format_text(c);
  EXPECT_NE(text.find("evals_to_5"), std::string::npos) << text;
}

TEST(Renderers, HistoryValuesAreTheAnalysisValues) {
  const std::vector<NamedResultSet> sets = {{"hand", hand_set()}};
  const auto value = [&](const std::string& metric, const std::string& solver) {
    HistoryQuery query;
    query.metric = HistoryMetric::parse(metric);
    query.solver = solver;
    return build_history(sets, query).entries.at(0).values.at(0);
  };
  EXPECT_DOUBLE_EQ(value("median_best_f", "s1"), 6.0);
  EXPECT_DOUBLE_EQ(value("median_wall_seconds", "s1"), 2.5);
  EXPECT_DOUBLE_EQ(value("success_rate:5", "s1"), 0.5);
  EXPECT_DOUBLE_EQ(value("success_rate:2", "s1"), 0.25);
  EXPECT_DOUBLE_EQ(value("success_rate:2", "s2"), 1.0);
  EXPECT_TRUE(std::isnan(value("success_rate:3", "s1")));  // not a target of the campaign
}

TEST(Renderers, ReportSummaryTableShowsTheAnalysis) {
  const fs::path dir =
      fs::temp_directory_path() / ("gfo-renderers-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ReportOptions options;
  options.out_dir = dir;
  options.problem_lookup = [](const std::string&) -> std::optional<Problem> {
    return std::nullopt;
  };
  const ReportOutput output = write_report(hand_set(), options);
  std::ifstream in(output.index);
  std::stringstream page;
  page << in.rdbuf();
  fs::remove_all(dir);
  const std::string html = page.str();
  EXPECT_NE(html.find("<th>success f &le; 5</th><th>ERT 5</th><th>success f &le; 2</th><th>ERT "
                      "2</th><th>success f &le; 0.5</th><th>ERT 0.5</th>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<tr><td>s1</td><td>4</td><td>1</td><td>6 [2.5, 11.75]</td><td>2/4</td>"
                      "<td>72.5</td><td>1/4</td><td>210</td><td>0/4</td><td>inf</td><td>2.5</td>"
                      "</tr>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<tr><td>s2</td><td>1</td><td>0</td><td>1.5 [1.5, 1.5]</td><td>1/1</td>"
                      "<td>7</td><td>1/1</td><td>7</td><td>0/1</td><td>inf</td><td>2</td></tr>"),
            std::string::npos)
      << html;
}

}  // namespace
}  // namespace gfo::report
