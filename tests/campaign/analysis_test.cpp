// The analysis of a result set against values worked by hand on small made-up result sets
// (quartiles by type 7 of Hyndman and Fan, COCO's ERT, success rates, times), the summary's
// CSV against the same hand values, and a result set with 200000 targets.
#include <gfo/campaign/analysis.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include <gfo/campaign/statistics.hpp>
#include <gfo/campaign/summary.hpp>
#include <gfo/common/parameters.hpp>

namespace gfo::campaign {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Trial make_trial(const std::string& problem, const std::string& label,
                 std::vector<TracePoint> trace, std::uint64_t evaluations, double wall_seconds,
                 double objective_seconds) {
  Trial trial;
  trial.run.problem = problem;
  trial.run.trace = std::move(trace);
  trial.run.best_f = trial.run.trace.empty() ? kInf : trial.run.trace.back().best_f;
  trial.run.evaluations = evaluations;
  trial.run.termination = Termination::budget_exhausted;
  trial.run.wall_seconds = wall_seconds;
  trial.run.cpu_seconds = 0.9 * wall_seconds;
  trial.run.objective_seconds = objective_seconds;
  trial.label = label;
  trial.solver_id = "mc";
  return trial;
}

// Campaign: problem p with targets 5, 2, 0.5; solvers s1, s2. Trials of s1:
//   A improves at 1 (10), 5 (4), 20 (1), runs 100 evaluations, 1 s wall, 0.5 s objective;
//   B at 1 (8), 50 (3), runs 100, 2 s, 0.5 s;
//   C at 1 (9), fails after 60, 3 s, 2.5 s;
//   D at 2 (20), stops after 30, 4 s, 5 s (more objective than wall time: timer noise).
// s2 has one trial on p; a trial of problem q (not in the campaign, no targets there) by s2
// lists target 1 in its evaluations_to_target, and comes first in the set.
// A stores its hits in the campaign's order, B in another order, C only for 5, D none.
ResultSet hand_set() {
  ResultSet set;
  set.campaign.problems = {"p"};
  set.campaign.solvers = {{"s1", "mc", {}}, {"s2", "mc", {}}};
  set.campaign.targets = {{"p", {5.0, 2.0, 0.5}}};
  Trial q = make_trial("q", "s2", {{3, 0.5}}, 10, 1.0, 0.0);
  q.evaluations_to_target = {{1.0, 3}};
  set.trials.push_back(q);
  Trial a = make_trial("p", "s1", {{1, 10.0}, {5, 4.0}, {20, 1.0}}, 100, 1.0, 0.5);
  a.evaluations_to_target = {{5.0, 5}, {2.0, 20}, {0.5, std::nullopt}};
  Trial b = make_trial("p", "s1", {{1, 8.0}, {50, 3.0}}, 100, 2.0, 0.5);
  b.evaluations_to_target = {{0.5, std::nullopt}, {5.0, 50}, {2.0, std::nullopt}};
  Trial c = make_trial("p", "s1", {{1, 9.0}}, 60, 3.0, 2.5);
  c.run.termination = Termination::failed;
  c.evaluations_to_target = {{5.0, std::nullopt}};
  Trial d = make_trial("p", "s1", {{2, 20.0}}, 30, 4.0, 5.0);
  Trial e = make_trial("p", "s2", {{7, 1.5}}, 100, 2.0, 1.0);
  set.trials.push_back(a);
  set.trials.push_back(e);
  set.trials.push_back(b);
  set.trials.push_back(c);
  set.trials.push_back(d);
  return set;
}

TEST(Analysis, GroupsInCampaignOrderThenTheOthersWithTheirTrialsInOrder) {
  const ResultSet set = hand_set();
  const Analysis analysis = analyze(set);
  EXPECT_EQ(analysis.problems, (std::vector<std::string>{"p", "q"}));
  EXPECT_EQ(analysis.solvers, (std::vector<std::string>{"s1", "s2"}));
  ASSERT_EQ(analysis.groups.size(), 3u);
  EXPECT_EQ(analysis.groups[0].problem, "p");
  EXPECT_EQ(analysis.groups[0].solver_label, "s1");
  EXPECT_EQ(analysis.groups[1].solver_label, "s2");
  EXPECT_EQ(analysis.groups[2].problem, "q");
  const GroupAnalysis* s1 = analysis.find("p", "s1");
  ASSERT_NE(s1, nullptr);
  EXPECT_EQ(s1, &analysis.groups[0]);
  EXPECT_EQ(analysis.find("q", "s1"), nullptr);
  ASSERT_EQ(s1->trials.size(), 4u);
  EXPECT_EQ(s1->trials[0], &set.trials[1]);  // A, B, C, D as in the set
  EXPECT_EQ(s1->trials[1], &set.trials[3]);
  EXPECT_EQ(s1->trials[3], &set.trials[5]);
}

TEST(Analysis, CountsQuartilesAndTimesByHand) {
  const ResultSet set = hand_set();
  const Analysis analysis = analyze(set);
  const GroupAnalysis& g = *analysis.find("p", "s1");
  EXPECT_EQ(g.failures, 1u);
  EXPECT_EQ(g.solver_id, "mc");
  // best values 1, 3, 9, 20; h = 3p: q1 at 0.75 -> 1 + 0.75 * 2, median at 1.5 -> 3 + 0.5 * 6,
  // q3 at 2.25 -> 9 + 0.25 * 11.
  EXPECT_EQ(g.best_f.values, (std::vector<double>{1, 3, 9, 20}));
  EXPECT_DOUBLE_EQ(g.best_f.quartiles.q1, 2.5);
  EXPECT_DOUBLE_EQ(g.best_f.quartiles.median, 6.0);
  EXPECT_DOUBLE_EQ(g.best_f.quartiles.q3, 11.75);
  // wall 1, 2, 3, 4.
  EXPECT_DOUBLE_EQ(g.wall_seconds.quartiles.q1, 1.75);
  EXPECT_DOUBLE_EQ(g.wall_seconds.quartiles.median, 2.5);
  EXPECT_DOUBLE_EQ(g.wall_seconds.quartiles.q3, 3.25);
  EXPECT_DOUBLE_EQ(g.cpu_seconds.quartiles.median, 0.9 * 2.5);
  // objective 0.5, 0.5, 2.5, 5: median 1.5.
  EXPECT_DOUBLE_EQ(g.objective_seconds.quartiles.median, 1.5);
  // outside the objective: 0.5, 1.5, 0.5, 0 (not -1): sorted 0, 0.5, 0.5, 1.5.
  EXPECT_EQ(g.solver_seconds.values, (std::vector<double>{0.5, 1.5, 0.5, 0.0}));
  EXPECT_DOUBLE_EQ(g.solver_seconds.quartiles.q1, 0.375);
  EXPECT_DOUBLE_EQ(g.solver_seconds.quartiles.median, 0.5);
  EXPECT_DOUBLE_EQ(g.solver_seconds.quartiles.q3, 0.75);
  EXPECT_DOUBLE_EQ(g.objective_share, 8.5 / 10.0);
}

TEST(Analysis, TargetsErtAndSuccessRatesByHand) {
  const ResultSet set = hand_set();
  const Analysis analysis = analyze(set);
  const GroupAnalysis& g = *analysis.find("p", "s1");
  ASSERT_EQ(g.targets.size(), 3u);
  const TargetAnalysis& t5 = g.targets[0];
  EXPECT_EQ(t5.target, 5.0);
  // A at 5, B at 50, C never (60 spent), D never (30 spent): (5 + 50 + 60 + 30) / 2.
  EXPECT_EQ(t5.evaluations.values, (std::vector<double>{5, 50, kInf, kInf}));
  EXPECT_EQ(t5.successes, 2u);
  EXPECT_DOUBLE_EQ(t5.success_rate, 0.5);
  ASSERT_TRUE(t5.ert.has_value());
  EXPECT_DOUBLE_EQ(*t5.ert, 72.5);
  // Sorted 5, 50, inf, inf: q1 = 5 + 0.75 * 45; the median lies between 50 and inf: inf.
  EXPECT_DOUBLE_EQ(t5.evaluations.quartiles.q1, 38.75);
  EXPECT_EQ(t5.evaluations.quartiles.median, kInf);
  // f <= 2: A at 20 only; D's hit comes from its trace (never): (20 + 100 + 60 + 30) / 1.
  EXPECT_EQ(g.targets[1].evaluations.values, (std::vector<double>{20, kInf, kInf, kInf}));
  EXPECT_DOUBLE_EQ(*g.targets[1].ert, 210.0);
  EXPECT_DOUBLE_EQ(g.targets[1].success_rate, 0.25);
  EXPECT_FALSE(g.targets[2].ert.has_value());
  EXPECT_EQ(g.targets[2].successes, 0u);
  EXPECT_DOUBLE_EQ(g.targets[2].success_rate, 0.0);

  EXPECT_EQ(g.find_target(2.0), &g.targets[1]);
  EXPECT_EQ(g.find_target(0.5), &g.targets[2]);
  EXPECT_EQ(g.find_target(3.0), nullptr);
  EXPECT_EQ(g.find_target(std::numeric_limits<double>::quiet_NaN()), nullptr);

  // A group whose problem has no campaign targets takes its first trial's.
  const GroupAnalysis& q = *analysis.find("q", "s2");
  ASSERT_EQ(q.targets.size(), 1u);
  EXPECT_EQ(q.targets[0].target, 1.0);
  EXPECT_DOUBLE_EQ(*q.targets[0].ert, 3.0);
}

TEST(Analysis, StoredEvaluationsToTargetAreUsedAndTheTraceFillsTheRest) {
  ResultSet set;
  set.campaign.problems = {"p"};
  set.campaign.solvers = {{"s", "mc", {}}};
  set.campaign.targets = {{"p", {5.0, 2.0}}};
  // The trace reaches 5 at 40 and 2 at 90; the stored list says 5 at 30 and lacks 2.
  Trial trial = make_trial("p", "s", {{1, 9.0}, {40, 4.0}, {90, 2.0}}, 100, 1.0, 0.5);
  trial.evaluations_to_target = {{5.0, 30}};
  set.trials.push_back(trial);
  const Analysis analysis = analyze(set);
  const GroupAnalysis& g = analysis.groups.at(0);
  EXPECT_EQ(g.targets[0].evaluations.values, (std::vector<double>{30}));
  EXPECT_EQ(g.targets[1].evaluations.values, (std::vector<double>{90}));
}

TEST(EvaluationsToReachEach, AgreesWithTheScanOnRandomTraces) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> value(0.0, 10.0);
  for (int round = 0; round < 200; ++round) {
    std::vector<TracePoint> trace;
    std::uint64_t evaluation = 0;
    const int length = static_cast<int>(rng() % 12);
    for (int i = 0; i < length; ++i) {
      evaluation += 1 + rng() % 5;
      // Not always improving, and now and then NaN: the first point at or below the target
      // counts all the same.
      const double f = rng() % 9 == 0 ? std::numeric_limits<double>::quiet_NaN() : value(rng);
      trace.push_back({evaluation, f});
    }
    std::vector<double> targets;
    for (int k = 0; k < 8; ++k)
      targets.push_back(k == 0 && !trace.empty() ? trace.back().best_f : value(rng));
    const auto hits = evaluations_to_reach_each(trace, targets);
    ASSERT_EQ(hits.size(), targets.size());
    for (std::size_t k = 0; k < targets.size(); ++k)
      EXPECT_EQ(hits[k], evaluations_to_reach(trace, targets[k])) << "round " << round;
  }
}

TEST(Summary, RowsAndCsvCarryTheAnalysis) {
  const ResultSet set = hand_set();
  const Analysis analysis = analyze(set);
  const auto rows = summarize(set, analysis);
  ASSERT_EQ(rows.size(), 2u);  // q is not a problem of the campaign
  EXPECT_EQ(rows[0].solver_label, "s1");
  EXPECT_EQ(rows[1].solver_label, "s2");
  const std::string csv = summary_csv(rows);
  const std::string expected =
      "problem,solver,trials,failures,best_f_median,best_f_q1,best_f_q3,success_rate_5,ert_5,"
      "success_rate_2,ert_2,success_rate_0.5,ert_0.5,wall_seconds_median,objective_share\n"
      "p,s1,4,1,6,2.5,11.75,0.5,72.5,0.25,210,0,,2.5,0.85\n"
      // s2: one trial, best 1.5 at 7 of 100: reaches 5 and 2, not 0.5.
      "p,s2,1,0,1.5,1.5,1.5,1,7,1,7,0,,2,0.5\n";
  EXPECT_EQ(csv, expected);
  EXPECT_EQ(summary_csv(summarize(set)), expected);
}

TEST(Summary, ColumnsAreTheUnionOfTargetsInOrderOfFirstAppearance) {
  std::vector<SummaryRow> rows(2);
  rows[0].problem = "a";
  rows[0].solver_label = "s";
  rows[0].targets = {{3.0, 1.0, 2.0}, {1.0, 0.0, std::nullopt}};
  rows[1].problem = "b";
  rows[1].solver_label = "s";
  rows[1].targets = {{2.0, 0.5, 8.0}, {3.0, 0.25, 16.0}, {3.0, 0.0, std::nullopt}};
  const std::string csv = summary_csv(rows);
  EXPECT_NE(csv.find(",success_rate_3,ert_3,success_rate_1,ert_1,success_rate_2,ert_2,"),
            std::string::npos)
      << csv;
  // a has no target 2; b has no target 1 and its first entry of 3 counts.
  EXPECT_NE(csv.find("\na,s,0,0,0,0,0,1,2,0,,,,0,0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nb,s,0,0,0,0,0,0.25,16,,,0.5,8,0,0\n"), std::string::npos) << csv;
}

// 200000 targets on one problem, two solvers: one whose trials store their hits, one whose
// hits come from the trace. A summary that scanned the targets for each target (as a search
// of the columns, or of a trial's list, would) makes about 4e10 steps per row here; this one
// makes a few million. The values are checked against a formula for the hits.
TEST(Summary, TwoHundredThousandTargets) {
  constexpr std::size_t kTargets = 200000;
  constexpr std::size_t kTrace = 1000;
  ResultSet set;
  set.campaign.problems = {"p"};
  set.campaign.solvers = {{"stored", "mc", {}}, {"traced", "mc", {}}};
  std::vector<double> targets(kTargets);
  // Trace point i has best value kTrace - i. Target j = kTrace - 1 - j kTrace / kTargets is
  // first reached at i = 1 + ceil(j kTrace / kTargets), never when that is kTrace or more.
  for (std::size_t j = 0; j < kTargets; ++j)
    targets[j] = static_cast<double>(kTrace - 1) -
                 static_cast<double>(j * kTrace) / static_cast<double>(kTargets);
  const auto hit_point = [](std::size_t j) { return 1 + (j * kTrace + kTargets - 1) / kTargets; };
  set.campaign.targets["p"] = targets;
  const auto evaluation_at = [](std::size_t i, std::uint64_t k) { return 1 + 10 * i + k; };
  for (const std::string label : {"stored", "traced"})
    for (std::uint64_t k = 0; k < 2; ++k) {
      Trial trial;
      trial.run.problem = "p";
      trial.label = label;
      trial.solver_id = "mc";
      trial.run.evaluations = 10 * kTrace + 5;
      trial.run.wall_seconds = 1.0;
      for (std::size_t i = 0; i < kTrace; ++i)
        trial.run.trace.push_back({evaluation_at(i, k), static_cast<double>(kTrace - i)});
      trial.run.best_f = 1.0;
      if (label == "stored")
        for (std::size_t j = 0; j < kTargets; ++j) {
          TargetHit hit{targets[j], std::nullopt};
          if (hit_point(j) < kTrace) hit.evaluations = evaluation_at(hit_point(j), k);
          trial.evaluations_to_target.push_back(hit);
        }
      set.trials.push_back(std::move(trial));
    }
  const std::string csv = summary_csv(summarize(set));

  std::istringstream lines(csv);
  std::string header, stored_row, traced_row, extra;
  ASSERT_TRUE(std::getline(lines, header));
  ASSERT_TRUE(std::getline(lines, stored_row));
  ASSERT_TRUE(std::getline(lines, traced_row));
  EXPECT_FALSE(std::getline(lines, extra));
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ','))
      cells.push_back(cell);
    return cells;
  };
  const auto names = split(header);
  const auto stored = split(stored_row);
  const auto traced = split(traced_row);
  ASSERT_EQ(names.size(), 7 + 2 * kTargets + 2);
  ASSERT_EQ(stored.size(), names.size());
  // The hits read from the trace are the stored ones: the rows differ only in the label.
  auto expected_traced = stored;
  expected_traced[1] = "traced";
  EXPECT_EQ(traced, expected_traced);
  std::size_t checked_hits = 0;
  for (std::size_t j = 0; j < kTargets; j += 997) {
    const std::size_t column = 7 + 2 * j;
    ASSERT_EQ(names[column], "success_rate_" + format_real(targets[j]));
    const std::size_t i = hit_point(j);
    if (i >= kTrace) {
      EXPECT_EQ(stored[column], "0") << j;
      EXPECT_EQ(stored[column + 1], "") << j;
      continue;
    }
    // Both trials hit at trace point i (evaluations 1 + 10 i and 2 + 10 i): ERT is their mean.
    EXPECT_EQ(stored[column], "1") << j;
    EXPECT_EQ(stored[column + 1], format_real(static_cast<double>(3 + 20 * i) / 2.0)) << j;
    ++checked_hits;
  }
  EXPECT_GT(checked_hits, 150u);
  // The last target is never reached; then come the wall time and the objective share.
  EXPECT_EQ(stored[names.size() - 4], "0");
  EXPECT_EQ(stored[names.size() - 3], "");
}

}  // namespace
}  // namespace gfo::campaign
