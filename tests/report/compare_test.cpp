// compare against planted regressions: one small campaign run four ways, interleaved trial by
// trial (campaign_fixture.hpp): as is twice, with one solver given a tiny budget share (a
// quality regression), and with one solver busy-waiting before each evaluation (a time
// regression). The verdicts are checked against what was planted, never against printed output.
#include <gfo/report/compare.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <thread>

#include <gfo/report/compare_builds.hpp>

#include "tests/report/campaign_fixture.hpp"

namespace gfo::report {
namespace {

using testing::CampaignSetup;

CampaignSetup base_setup() {
  CampaignSetup setup;
  setup.problems = {testing::sphere_2d(), testing::rastrigin_2d()};
  setup.targets = {{1.0, 1e-2}, {5.0, 1.0}};
  setup.solvers = {{"uniform"}, {"uniform-control"}};
  setup.budget = 1000;
  setup.repetitions = 10;
  return setup;
}

struct Sets {
  campaign::ResultSet base, again, poor, slow;
};

const Sets& sets() {
  static const Sets s = [] {
    CampaignSetup poor = base_setup();
    poor.solvers[0].budget_share = 0.001;  // 1 of 1000 evaluations
    CampaignSetup slow = base_setup();
    slow.solvers[0].spin_us = 5.0;  // about 5 ms more per trial
    auto all = testing::run_interleaved({base_setup(), base_setup(), poor, slow});
    return Sets{all[0], all[1], all[2], all[3]};
  }();
  return s;
}

const PairComparison& pair(const Comparison& c, const std::string& problem,
                           const std::string& solver) {
  for (const auto& p : c.pairs)
    if (p.problem == problem && p.solver_label == solver) return p;
  throw std::runtime_error("no pair " + problem + " / " + solver);
}

const MeasureComparison& measure(const PairComparison& p, const std::string& name) {
  for (const auto& m : p.measures)
    if (m.measure == name) return m;
  throw std::runtime_error("no measure " + name);
}

void log_p_values(const Comparison& c, const char* title) {
  std::cout << "--- " << title << "\n" << format_text(c);
}

// The same trials twice: every quality measure identical, none a regression. Times are not
// asserted here: trials of a millisecond measured on a shared machine can be slowed for a while by
// another process, which is a real difference in time, not a false alarm; the time measures'
// verdicts are tested with a solver made slower on purpose (BusyWaitingSolverIsATimeRegression).
TEST(Compare, TwoRunsOfTheSameCampaignShowNoRegression) {
  const Comparison c = compare_results(sets().base, sets().again, {});
  log_p_values(c, "same campaign twice");
  ASSERT_EQ(c.pairs.size(), 4u);
  EXPECT_EQ(c.tests, 4u * 7u);  // best_f, two targets, four times
  EXPECT_TRUE(c.machine_differences.empty());
  std::size_t time_regressions = 0;
  for (const auto& p : c.pairs)
    for (const auto& m : p.measures)
      if (m.kind != MeasureKind::quality && m.regression) ++time_regressions;
  EXPECT_EQ(c.regressions(), time_regressions);
  if (time_regressions == 0) {
    EXPECT_EQ(exit_status(c), kCompareNoRegression);
  }
  for (const auto& p : c.pairs) {
    EXPECT_EQ(p.matched_trials, 10u);
    EXPECT_EQ(p.identical_trials, 10u) << p.problem << " / " << p.solver_label;
    EXPECT_FALSE(p.options_differ);
    EXPECT_TRUE(p.identical());  // the same trials: every quality measure identical
    for (const auto& m : p.measures) {
      if (m.kind == MeasureKind::quality) {
        EXPECT_DOUBLE_EQ(m.test.p_value, 1.0) << m.measure;
        EXPECT_TRUE(m.identical) << m.measure;
      }
      if (m.kind == MeasureKind::quality) {
        EXPECT_FALSE(m.regression) << p.problem << " / " << p.solver_label << " " << m.measure;
      }
    }
  }
}

TEST(Compare, TinyBudgetShareIsAQualityRegression) {
  const Comparison c = compare_results(sets().base, sets().poor, {});
  log_p_values(c, "uniform with 0.1% of the budget");
  for (const char* problem : {"test-sphere-2", "test-rastrigin-2"}) {
    const auto& poor = pair(c, problem, "uniform");
    EXPECT_TRUE(poor.options_differ);
    EXPECT_EQ(poor.identical_trials, 0u);
    const auto& best = measure(poor, "best_f");
    EXPECT_TRUE(best.regression) << problem << " p Holm " << best.p_adjusted;
    EXPECT_EQ(best.change, Change::worse);
    EXPECT_GT(best.new_median, best.base_median);
    // The untouched solver is bit-identical and clean.
    const auto& control = pair(c, problem, "uniform-control");
    EXPECT_EQ(control.identical_trials, 10u);
    EXPECT_FALSE(control.regression());
  }
  // Fewer runs reach f <= 5 at all: evaluations to that target regress too.
  EXPECT_TRUE(measure(pair(c, "test-rastrigin-2", "uniform"), "evals_to_5").regression);
}

TEST(Compare, BusyWaitingSolverIsATimeRegression) {
  const Comparison c = compare_results(sets().base, sets().slow, {});
  log_p_values(c, "uniform busy-waiting 5 us per evaluation");
  for (const char* problem : {"test-sphere-2", "test-rastrigin-2"}) {
    const auto& slow = pair(c, problem, "uniform");
    EXPECT_TRUE(slow.options_differ);
    EXPECT_EQ(slow.identical_trials, 10u);  // same samples, only later
    EXPECT_TRUE(measure(slow, "wall_seconds").regression) << problem;
    EXPECT_TRUE(measure(slow, "solver_seconds").regression) << problem;
    EXPECT_GT(measure(slow, "wall_seconds").ratio, 2.0);
    EXPECT_FALSE(measure(slow, "best_f").regression);
    EXPECT_FALSE(pair(c, problem, "uniform-control").regression());
  }
}

TEST(Compare, AHighTimeRatioThresholdAcceptsTheSlowdown) {
  CompareOptions options;
  options.time_ratio = 1e6;
  EXPECT_EQ(compare_results(sets().base, sets().slow, options).regressions(), 0u);
}

TEST(Compare, DifferentBudgetsAreRefused) {
  campaign::ResultSet other = sets().again;
  other.campaign.budget = 2000;
  try {
    compare_results(sets().base, other, {});
    FAIL() << "expected CompareInputError";
  } catch (const CompareInputError& error) {
    EXPECT_NE(std::string(error.what()).find("budgets differ"), std::string::npos) << error.what();
  }
}

TEST(Compare, NothingInCommonIsRefused) {
  campaign::ResultSet other = sets().again;
  for (auto& trial : other.trials)
    trial.run.problem = "another-problem";
  EXPECT_THROW(compare_results(sets().base, other, {}), CompareInputError);
}

TEST(Compare, BadOptionsAreRefused) {
  CompareOptions options;
  options.alpha = 1.5;
  EXPECT_THROW(options.validate(), std::invalid_argument);
  options = {};
  options.time_ratio = 0.5;
  EXPECT_THROW(options.validate(), std::invalid_argument);
}

TEST(Compare, JsonAndMarkdownCarryTheVerdict) {
  const Comparison c = compare_results(sets().base, sets().poor, {});
  const auto json = to_json(c);
  EXPECT_EQ(json.at("regressions").get<std::size_t>(), c.regressions());
  EXPECT_GT(c.regressions(), 0u);
  EXPECT_NE(format_markdown(c).find("REGRESSION"), std::string::npos);
}

// Synthetic result sets of one (problem, solver) pair, one trial per value, for the cases the
// planted campaigns cannot make on demand: values in the last bit, other machines, few
// trials, failures. No targets: the measures are best_f and the four times.
struct Synthetic {
  std::vector<double> best_f;
  std::vector<double> wall_seconds{};  // empty: 1 + i / 100 for trial i
  nlohmann::json machine = {{"cpu_model", "CPU A"}, {"cores", 8}, {"compiler", "GCC 12.2.0"}};
  std::uint64_t first_seed = 1000;
  std::vector<std::size_t> failed{};  // trials that end with Termination::failed
};

campaign::ResultSet make(const Synthetic& setup) {
  campaign::ResultSet set;
  set.machine = setup.machine;
  set.campaign.name = "synthetic";
  set.campaign.budget = 100;
  set.campaign.problems = {"p"};
  set.campaign.solvers = {{"s", "s", {}}};
  for (std::size_t i = 0; i < setup.best_f.size(); ++i) {
    campaign::Trial trial;
    trial.label = trial.solver_id = trial.run.solver_id = "s";
    trial.run.problem = "p";
    trial.run.seed = setup.first_seed + i;
    trial.repetition = i + 1;
    set.campaign.repetitions.push_back(i + 1);
    trial.run.budget = trial.run.evaluations = 100;
    trial.run.best_f = setup.best_f[i];
    trial.run.termination = Termination::budget_exhausted;
    if (std::find(setup.failed.begin(), setup.failed.end(), i) != setup.failed.end())
      trial.run.termination = Termination::failed;
    if (std::isfinite(trial.run.best_f)) {
      trial.run.best_x = {0.0};
      trial.run.trace = {{1, trial.run.best_f}};
    }
    const double wall =
        setup.wall_seconds.empty() ? 1.0 + static_cast<double>(i) / 100 : setup.wall_seconds[i];
    trial.run.wall_seconds = trial.run.cpu_seconds = wall;
    trial.run.objective_seconds = wall / 2;
    set.trials.push_back(trial);
  }
  testing::measured_alike(set);
  return set;
}

std::vector<double> spread(std::size_t n, double from) {
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i)
    values[i] = from + static_cast<double>(i);
  return values;
}

std::vector<double> last_bit_up(std::vector<double> values) {
  for (double& v : values)
    v = std::nextafter(v, std::numeric_limits<double>::infinity());
  return values;
}

// A deterministic solver's value, one bit higher on another build: 10 trials of 0.5 against 10
// of the next double. Without a tolerance that is complete separation of two tie groups, which
// scipy.stats.mannwhitneyu([0.5] * 10, [nextafter(0.5, 1)] * 10, method="asymptotic") puts at
// p = 1.5937911688066244e-05: a regression after Holm over 5 tests. Within the default relative
// tolerance of 1e-12 the values tie: identical, no regression.
TEST(CompareTies, LastBitDifferencesAreIdenticalNotARegression) {
  const auto base = make({std::vector<double>(10, 0.5)});
  const auto next = make({last_bit_up(std::vector<double>(10, 0.5))});
  CompareOptions exact_ties;
  exact_ties.tie_tolerance = 0.0;
  const Comparison strict = compare_results(base, next, exact_ties);
  const MeasureComparison& strict_best = measure(strict.pairs.at(0), "best_f");
  EXPECT_NEAR(strict_best.test.p_value, 1.5937911688066244e-05, 1e-15);
  EXPECT_TRUE(strict_best.regression);

  const Comparison c = compare_results(base, next, {});
  const MeasureComparison& best = measure(c.pairs.at(0), "best_f");
  EXPECT_TRUE(best.identical);
  EXPECT_FALSE(best.regression);
  EXPECT_EQ(best.change, Change::same);
  EXPECT_DOUBLE_EQ(best.test.p_value, 1.0);
  EXPECT_TRUE(c.pairs.at(0).identical());
  EXPECT_EQ(exit_status(c), kCompareNoRegression);  // the times are the same too
  EXPECT_NE(format_text(c).find("best_f"), std::string::npos);
  const auto json = to_json(c);
  EXPECT_TRUE(json["pairs"][0]["identical"].get<bool>());
  EXPECT_TRUE(json["pairs"][0]["measures"][0]["identical"].get<bool>());
  EXPECT_EQ(json["pairs"][0]["measures"][0]["verdict"], "identical");
  EXPECT_NE(format_markdown(c).find("| identical |"), std::string::npos);
  // Spread values, each one bit up: identical one by one.
  const auto spread_base = make({spread(10, 1.0)});
  const auto spread_next = make({last_bit_up(spread(10, 1.0))});
  EXPECT_TRUE(
      measure(compare_results(spread_base, spread_next, {}).pairs.at(0), "best_f").identical);
  // A real difference is not swallowed: 1e-9 relative is above the tolerance.
  auto shifted = spread(10, 1.0);
  for (double& v : shifted)
    v *= 1.0 + 1e-9;
  EXPECT_FALSE(
      measure(compare_results(spread_base, make({shifted}), {}).pairs.at(0), "best_f").identical);
}

// The line that names the verdict "identical" in the text table.
TEST(CompareTies, TextSaysIdentical) {
  const auto base = make({std::vector<double>(5, 2.0)});
  const Comparison c = compare_results(base, base, {});
  const std::string text = format_text(c);
  const auto line = text.find("best_f");
  ASSERT_NE(line, std::string::npos);
  EXPECT_NE(text.substr(line, text.find('\n', line) - line).find("identical"), std::string::npos)
      << text;
}

nlohmann::json other_machine() {
  return {{"cpu_model", "CPU B"}, {"cores", 8}, {"compiler", "GCC 12.2.0"}};
}

// NEW ten times slower, 10 against 10 trials: complete separation, exact p = 2 / C(20, 10).
TEST(CompareMachines, TimesFromAnotherMachineAreNotRegressions) {
  const auto base = make({spread(10, 1.0)});
  Synthetic slow{spread(10, 1.0)};
  for (std::size_t i = 0; i < 10; ++i)
    slow.wall_seconds.push_back(10.0 + static_cast<double>(i));
  const Comparison same_machine = compare_results(base, make(slow), {});
  EXPECT_TRUE(measure(same_machine.pairs.at(0), "wall_seconds").regression);  // the control

  slow.machine = other_machine();
  const Comparison c = compare_results(base, make(slow), {});
  ASSERT_EQ(c.machine_differences.size(), 1u);
  EXPECT_EQ(c.machine_differences[0], "cpu_model: BASE CPU A, NEW CPU B");
  EXPECT_FALSE(c.times_compared);
  for (const auto& m : c.pairs.at(0).measures) {
    EXPECT_EQ(m.comparable, m.kind == MeasureKind::quality) << m.measure;
    EXPECT_FALSE(m.regression) << m.measure;
  }
  EXPECT_EQ(c.tests, 1u);  // best_f alone
  EXPECT_EQ(exit_status(c), kCompareNoRegression);
  // Said first, in every output.
  EXPECT_EQ(format_text(c).rfind("DIFFERENT MACHINES", 0), 0u) << format_text(c);
  EXPECT_EQ(format_markdown(c).find("DIFFERENT MACHINES"),
            std::string("# gfobench compare\n\n**").size());
  EXPECT_TRUE(to_json(c)["machines_differ"].get<bool>());
  EXPECT_NE(format_text(c).find("not comparable"), std::string::npos);

  CompareOptions across;
  across.compare_times_across_machines = true;
  const Comparison forced = compare_results(base, make(slow), across);
  EXPECT_TRUE(forced.times_compared);
  EXPECT_TRUE(measure(forced.pairs.at(0), "wall_seconds").regression);
}

TEST(CompareMachines, EachFieldAndLibraryCounts) {
  const auto base = make({spread(4, 1.0)});
  Synthetic other{spread(4, 1.0)};
  other.machine["libraries"] = {{"nlopt", "2.7.1"}};
  other.machine.erase("compiler");
  const auto c = compare_results(base, make(other), {});
  ASSERT_EQ(c.machine_differences.size(), 2u);
  EXPECT_EQ(c.machine_differences[0], "compiler: BASE GCC 12.2.0, NEW (missing)");
  EXPECT_EQ(c.machine_differences[1], "libraries/nlopt: BASE (missing), NEW 2.7.1");
  // date, commit and kernel are not machine identity.
  Synthetic later{spread(4, 1.0)};
  later.machine["date"] = "2030-01-01T00:00:00Z";
  later.machine["gfobench_commit"] = "abc";
  EXPECT_TRUE(compare_results(base, make(later), {}).machine_differences.empty());
}

// 3 against 3: the smallest two-sided p of the test is 2 / C(6, 3) = 2 / 20 = 0.1 (one of the
// 20 equally likely rankings, and its mirror), above alpha 0.05 before any correction: a
// complete separation is no regression, and compare must say it cannot tell.
TEST(ComparePower, ThreeAgainstThreeIsInconclusive) {
  const auto base = make({{1.0, 2.0, 3.0}});
  const auto worse = make({{10.0, 20.0, 30.0}});
  const Comparison c = compare_results(base, worse, {});
  const MeasureComparison& best = measure(c.pairs.at(0), "best_f");
  EXPECT_NEAR(best.minimum_p, 0.1, 1e-15);
  EXPECT_NEAR(best.test.p_value, 0.1, 1e-15);
  EXPECT_TRUE(best.underpowered);
  EXPECT_FALSE(best.regression);
  EXPECT_TRUE(c.inconclusive());
  EXPECT_EQ(exit_status(c), kCompareInconclusive);
  const std::string text = format_text(c);
  EXPECT_NE(text.find("3 BASE against 3 NEW trials give p >= 2 / C(6, 3) = 0.1"), std::string::npos)
      << text;
  EXPECT_NE(text.find("inconclusive"), std::string::npos);
  EXPECT_EQ(to_json(c)["status"], "inconclusive");
  EXPECT_EQ(to_json(c)["exit_status"], 3);
  // Identical values need no power: the same 3 against 3 is a clean "no regression".
  EXPECT_EQ(exit_status(compare_results(base, base, {})), kCompareNoRegression);
}

// 5 against 5: 2 / C(10, 5) = 2 / 252 = 0.00794; times 5 tests (best_f and four times) that is
// NEW ten times slower on a machine that ran the calibration ten times slower too (0.1 s
// against 0.01 s): the times are not comparable, never a regression; tested anyway, the raw
// ratio is 10 but the calibrated ratio 1, so it is still no regression.
TEST(CompareConditions, TimesUnderOtherConditionsAreNotRegressions) {
  const auto base = make({spread(10, 1.0)});
  Synthetic slow{spread(10, 1.0)};
  for (std::size_t i = 0; i < 10; ++i)
    slow.wall_seconds.push_back(10.0 * (1.0 + static_cast<double>(i) / 100));
  campaign::ResultSet slow_set = make(slow);
  const Comparison alike = compare_results(base, slow_set, {});
  EXPECT_TRUE(measure(alike.pairs.at(0), "wall_seconds").regression);  // the control

  slow_set.conditions.blocks[0].calibration.objective_seconds = 0.1;
  const Comparison c = compare_results(base, slow_set, {});
  ASSERT_EQ(c.conditions_differences.size(), 1u);
  EXPECT_NE(c.conditions_differences[0].find("took 10 times as long in NEW"), std::string::npos)
      << c.conditions_differences[0];
  const auto& wall = measure(c.pairs.at(0), "wall_seconds");
  EXPECT_FALSE(wall.comparable);
  EXPECT_EQ(wall.not_comparable, "other conditions");
  EXPECT_EQ(c.regressions(), 0u);
  EXPECT_EQ(exit_status(c), kCompareNoRegression);
  EXPECT_NE(format_text(c).find("DIFFERENT CONDITIONS"), std::string::npos) << format_text(c);
  EXPECT_NE(format_text(c).find("not comparable (other conditions)"), std::string::npos);

  CompareOptions forced;
  forced.compare_times_across_conditions = true;
  const Comparison tested = compare_results(base, slow_set, forced);
  const auto& forced_wall = measure(tested.pairs.at(0), "wall_seconds");
  EXPECT_TRUE(forced_wall.comparable);
  EXPECT_NEAR(forced_wall.ratio, 10.0, 1e-12);
  EXPECT_NEAR(forced_wall.normalised_ratio, 1.0, 1e-12);
  EXPECT_FALSE(forced_wall.regression);
}

// Two more threads taking turns on the cores (5 against 3 running or ready to run), the other
// figures alike: the times are not comparable, and no regression.
TEST(CompareConditions, MoreThreadsTakingTurnsAreOtherConditions) {
  const auto base = make({spread(10, 1.0)});
  Synthetic slow{spread(10, 1.0)};
  for (std::size_t i = 0; i < 10; ++i)
    slow.wall_seconds.push_back(10.0 + static_cast<double>(i));
  campaign::ResultSet busy = make(slow);
  busy.conditions.blocks[0].runnable = 5.0;
  campaign::ResultSet quiet = base;
  quiet.conditions.blocks[0].runnable = 3.0;
  const Comparison c = compare_results(quiet, busy, {});
  ASSERT_EQ(c.conditions_differences.size(), 1u);
  EXPECT_EQ(c.conditions_differences[0],
            "threads running or ready to run averaged 5 in NEW and 3 in BASE, apart by more than "
            "0.5: the trials took turns on the cores with more or fewer others");
  EXPECT_FALSE(measure(c.pairs.at(0), "wall_seconds").comparable);
  EXPECT_EQ(c.regressions(), 0u);
}

// The sets alike as a whole, but the pair's trials all started in a block where other
// processes kept 2 cores busy (one second of a 101-second run): that pair's times are not
// comparable, and a note says why.
TEST(CompareConditions, APairsOwnBlocksDecide) {
  const auto base = make({spread(10, 1.0)});
  Synthetic slow{spread(10, 1.0)};
  for (std::size_t i = 0; i < 10; ++i)
    slow.wall_seconds.push_back(10.0 + static_cast<double>(i));
  campaign::ResultSet busy = make(slow);
  campaign::ConditionsBlock second = busy.conditions.blocks[0];
  second.index = 1;
  second.start_seconds = 100.0;
  second.end_seconds = 101.0;
  second.other_cpu = 2.0;
  busy.conditions.blocks[0].end_seconds = 100.0;
  busy.conditions.blocks.push_back(second);
  for (auto& trial : busy.trials)
    trial.block = 1;
  const Comparison c = compare_results(base, busy, {});
  EXPECT_TRUE(c.conditions_differences.empty());  // 2 cores for 1 s of 101: 0.02 on average
  ASSERT_EQ(c.pairs.at(0).conditions_differences.size(), 1u);
  EXPECT_NE(c.pairs.at(0).conditions_differences[0].find("other processes kept busy 2 cores"),
            std::string::npos);
  EXPECT_FALSE(measure(c.pairs.at(0), "wall_seconds").comparable);
  EXPECT_EQ(c.regressions(), 0u);
  EXPECT_NE(format_text(c).find("p / s: times under other conditions"), std::string::npos)
      << format_text(c);
}

// BASE ran {s, t}, NEW only {s}, the same trials: no test regresses, but the coverage NEW
// lost cannot be called clean: inconclusive, with the missing pair named.
TEST(Compare, APairMissingFromNewIsInconclusive) {
  campaign::ResultSet base = make({spread(10, 1.0)});
  const campaign::ResultSet next = base;
  base.campaign.solvers.push_back({"t", "t", {}});
  for (std::size_t i = 0; i < 10; ++i) {
    campaign::Trial trial = base.trials[i];
    trial.label = trial.solver_id = trial.run.solver_id = "t";
    base.trials.push_back(trial);
  }
  const Comparison c = compare_results(base, next, {});
  EXPECT_EQ(c.regressions(), 0u);
  ASSERT_EQ(c.missing_pairs.size(), 1u);
  EXPECT_EQ(c.missing_pairs[0], "p / t");
  EXPECT_TRUE(c.inconclusive());
  EXPECT_EQ(exit_status(c), kCompareInconclusive);
  EXPECT_NE(format_text(c).find("NEW has no trials of 1 (problem, solver) pair of BASE: p / t"),
            std::string::npos)
      << format_text(c);
  // The other way round NEW covers more: nothing lost.
  EXPECT_EQ(exit_status(compare_results(next, base, {})), kCompareNoRegression);
}

// 0.0397 <= 0.05, so a complete separation is a regression. With 7 tests (two targets more) it
// would be 0.0556: underpowered.
TEST(ComparePower, FiveAgainstFiveReachesSignificanceAtFiveTests) {
  const auto base = make({{1.0, 2.0, 3.0, 4.0, 5.0}});
  const auto worse = make({{10.0, 20.0, 30.0, 40.0, 50.0}});
  const Comparison c = compare_results(base, worse, {});
  EXPECT_EQ(c.tests, 5u);
  const MeasureComparison& best = measure(c.pairs.at(0), "best_f");
  EXPECT_NEAR(best.minimum_p, 2.0 / 252.0, 1e-15);
  EXPECT_FALSE(best.underpowered);
  EXPECT_TRUE(best.regression);
  EXPECT_EQ(exit_status(c), kCompareRegression);
  CompareOptions strict;
  strict.alpha = 0.0397;  // just below 5 * 2 / 252 = 0.03968...: 0.0397 still reaches
  EXPECT_FALSE(measure(compare_results(base, worse, strict).pairs.at(0), "best_f").underpowered);
  strict.alpha = 0.0396;
  EXPECT_TRUE(measure(compare_results(base, worse, strict).pairs.at(0), "best_f").underpowered);
}

TEST(CompareFailures, ATrialThatNowFailsIsARegression) {
  const auto base = make({spread(10, 1.0)});
  Synthetic broken{spread(10, 1.0)};
  broken.failed = {3};  // recorded failure, with a value found before failing
  const Comparison c = compare_results(base, make(broken), {});
  const PairComparison& pair = c.pairs.at(0);
  EXPECT_FALSE(measure(pair, "best_f").regression);  // one value of ten: no significant shift
  EXPECT_EQ(pair.newly_failed_seeds, std::vector<std::uint64_t>{1003});
  EXPECT_TRUE(pair.failure_regression);
  EXPECT_EQ(c.regressions(), 1u);
  EXPECT_EQ(exit_status(c), kCompareRegression);
  EXPECT_NE(format_text(c).find("succeeded in BASE, failed in NEW: 1 (seeds 1003)"),
            std::string::npos)
      << format_text(c);

  Synthetic infeasible{spread(10, 1.0)};
  infeasible.best_f[7] = std::numeric_limits<double>::infinity();  // no feasible point
  const Comparison none = compare_results(base, make(infeasible), {});
  EXPECT_EQ(none.pairs.at(0).newly_failed_seeds, std::vector<std::uint64_t>{1007});
  EXPECT_EQ(exit_status(none), kCompareRegression);

  // Other seeds: more failures than in BASE all the same.
  infeasible.first_seed = 5000;
  const Comparison unmatched = compare_results(base, make(infeasible), {});
  EXPECT_EQ(unmatched.pairs.at(0).matched_trials, 0u);
  EXPECT_TRUE(unmatched.pairs.at(0).failure_regression);
  // Even at 3 against 3, where no p-value can be significant.
  Synthetic few{{1.0, 2.0, 3.0}};
  const auto few_base = make(few);
  few.failed = {0};
  EXPECT_EQ(exit_status(compare_results(few_base, make(few), {})), kCompareRegression);
  // A trial that failed in BASE and fails again is no regression.
  EXPECT_FALSE(compare_results(make(broken), make(broken), {}).pairs.at(0).failure_regression);
}

// compare-builds' verdict on made-up pairs: NEW's objective time is OLD's times 1.05 times a
// noise factor exp(e_i) whose e_i are symmetric about 0 (+-0.01, +-0.02, ...), so the log ratios
// are log 1.05 + e_i, symmetric about log 1.05: the Hodges-Lehmann estimate is exactly 1.05 and
// its interval holds it. Wall time is unchanged (ratio 1 in every trial: no difference).
TEST(CompareBuilds, AFivePercentObjectiveSlowdownIsFoundWithItsRatio) {
  const auto old_results = make({spread(20, 1.0)});
  auto new_results = old_results;
  for (std::size_t i = 0; i < new_results.trials.size(); ++i) {
    const double noise = 0.01 * static_cast<double>(i / 2 + 1) * (i % 2 == 0 ? 1.0 : -1.0);
    new_results.trials[i].run.objective_seconds *= 1.05 * std::exp(noise);
  }
  const std::vector<bool> old_first(20, true);
  const BuildsComparison c = compare_builds(old_results, new_results, old_first, {}, "old", "new");
  EXPECT_EQ(c.identical_trials, 20u);
  const PairedMeasure& objective = c.overall.at(2);
  ASSERT_EQ(objective.measure, "objective_seconds");
  EXPECT_NEAR(objective.ratio, 1.05, 1e-12);
  EXPECT_LT(objective.lower, 1.05);
  EXPECT_GT(objective.upper, 1.05);
  EXPECT_TRUE(objective.regression);
  EXPECT_EQ(c.overall.at(0).test.nonzero, 0u);  // wall: the same in every trial
  EXPECT_FALSE(c.overall.at(0).regression);
  EXPECT_EQ(exit_status(c), kCompareRegression);
  EXPECT_NE(format_text(c).find("all trials: objective_seconds x1.05"), std::string::npos)
      << format_text(c);
  // Above the threshold it is a significant change, not a regression.
  BuildsOptions lenient;
  lenient.time_ratio = 1.1;
  const BuildsComparison within =
      compare_builds(old_results, new_results, old_first, lenient, "old", "new");
  EXPECT_TRUE(within.overall.at(2).significant);
  EXPECT_FALSE(within.overall.at(2).regression);
  EXPECT_EQ(exit_status(within), kCompareNoRegression);
}

// Two trials cannot reach significance over four tests (4 * 2 / 2^2 > 0.05): inconclusive.
TEST(CompareBuilds, TooFewTrialsAreInconclusive) {
  const auto old_results = make({spread(2, 1.0)});
  auto new_results = old_results;
  for (auto& trial : new_results.trials)
    trial.run.wall_seconds *= 1.5;
  const BuildsComparison c =
      compare_builds(old_results, new_results, {true, false}, {}, "old", "new");
  EXPECT_TRUE(c.overall.at(0).underpowered);
  EXPECT_EQ(exit_status(c), kCompareInconclusive);
}

#ifdef GFOBENCH_PATH
// The exit status of `gfobench compare`: 0 clean, 1 regression, 2 bad input, 3 inconclusive.
TEST(CompareCommand, ExitStatus) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("gfo-compare-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  campaign::save_results_atomically(sets().base, dir / "base.json");
  campaign::save_results_atomically(sets().again, dir / "again.json");
  campaign::save_results_atomically(sets().poor, dir / "poor.json");
  const auto run = [&](const std::string& arguments) {
    const std::string command = std::string(GFOBENCH_PATH) + " compare " + arguments + " > " +
                                (dir / "out.txt").string() + " 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const std::string base = (dir / "base.json").string();
  EXPECT_EQ(run(base + " " + (dir / "again.json").string()), 0);
  EXPECT_EQ(run(base + " " + (dir / "poor.json").string() + " --format json"), 1);
  EXPECT_EQ(run(base + " " + (dir / "missing.json").string()), 2);
  campaign::ResultSet other_budget = sets().again;
  other_budget.campaign.budget = 5000;
  campaign::save_results_atomically(other_budget, dir / "budget.json");
  EXPECT_EQ(run(base + " " + (dir / "budget.json").string()), 2);
  campaign::save_results_atomically(make({{1.0, 2.0, 3.0}}), dir / "few.json");
  campaign::save_results_atomically(make({{10.0, 20.0, 30.0}}), dir / "few_worse.json");
  EXPECT_EQ(run((dir / "few.json").string() + " " + (dir / "few_worse.json").string()), 3);
  EXPECT_EQ(run((dir / "few.json").string() + " " + (dir / "few.json").string()), 0);
  EXPECT_EQ(run(base + " " + base + " --tie-tolerance -1"), 2);
  Synthetic slow{spread(10, 1.0)};
  for (std::size_t i = 0; i < 10; ++i)
    slow.wall_seconds.push_back(10.0 + static_cast<double>(i));
  slow.machine = other_machine();
  campaign::save_results_atomically(make({spread(10, 1.0)}), dir / "fast.json");
  campaign::save_results_atomically(make(slow), dir / "slow_elsewhere.json");
  const std::string pair =
      (dir / "fast.json").string() + " " + (dir / "slow_elsewhere.json").string();
  EXPECT_EQ(run(pair), 0);
  EXPECT_EQ(run(pair + " --compare-times-across-machines"), 1);
  std::filesystem::remove_all(dir);
}

// report and history through the command line, on the same files.
TEST(CompareCommand, ReportAndHistoryRun) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("gfo-commands-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir / "base");
  campaign::save_results_atomically(sets().base, dir / "base" / "results.json");
  campaign::save_results_atomically(sets().poor, dir / "poor.json");
  const auto run = [&](const std::string& arguments) {
    const std::string command =
        std::string(GFOBENCH_PATH) + " " + arguments + " > " + (dir / "out.txt").string() + " 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("report " + (dir / "base").string()), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "base" / "report" / "index.html"));
  EXPECT_EQ(run("history " + (dir / "base").string() + " " + (dir / "poor.json").string() +
                " --solver uniform --plot " + (dir / "history.png").string()),
            0);
  EXPECT_TRUE(std::filesystem::exists(dir / "history.png"));
  EXPECT_EQ(run("history " + (dir / "poor.json").string() + " --metric mean"), 2);
  std::filesystem::remove_all(dir);
}

// compare-builds through the command line: one build against itself on a small campaign gives
// identical quality and no regression; a missing program is bad input.
TEST(CompareCommand, CompareBuildsOfOneProgram) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("gfo-builds-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream campaign(dir / "c.toml");
    campaign << "name = \"c\"\nbudget = 2000\nrepetitions = 8\nproblems = [\"branin\"]\n"
                "solvers = [\"mc\", \"cmaes\"]\n";
  }
  const auto run = [&](const std::string& arguments) {
    const std::string command = std::string(GFOBENCH_PATH) + " compare-builds " + arguments +
                                " > " + (dir / "out.json").string() + " 2> " +
                                (dir / "err.txt").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const std::string program = GFOBENCH_PATH;
  const int status = run(program + " " + program + " " + (dir / "c.toml").string() + " --out " +
                         (dir / "out").string() + " --format json");
  EXPECT_TRUE(status == 0 || status == 3) << status;  // the same build: never a regression
  std::ifstream in(dir / "out.json");
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json.at("trials").get<std::size_t>(), 16u);
  EXPECT_EQ(json.at("identical_trials").get<std::size_t>(), 16u);
  // ABBA within each slot: half each way, give or take one a slot (2 slots on this machine,
  // or more where it has more cores).
  const auto old_first = json.at("old_first").get<std::size_t>();
  EXPECT_GE(old_first, 8u - std::min<std::size_t>(8, std::thread::hardware_concurrency()));
  EXPECT_LE(old_first, 8u + std::thread::hardware_concurrency());
  EXPECT_EQ(json.at("regressions").get<std::size_t>(), 0u);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "old" / "results.json"));
  EXPECT_EQ(campaign::load_results(dir / "out" / "new").trials.size(), 16u);
  EXPECT_EQ(run("/no/such/gfobench " + program), 2);
  std::filesystem::remove_all(dir);
}
#endif

}  // namespace
}  // namespace gfo::report
