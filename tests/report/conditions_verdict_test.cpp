// The rules that make two sets of times comparable or not (conditions_verdict.hpp), each on
// made-up summaries whose figures are worked by hand, and their effect on compare.
#include <gfo/report/conditions_verdict.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace gfo::report {
namespace {

campaign::ConditionsSummary summary(double calibration, double other, double steal = 0.0,
                                    double spread = 1.0) {
  campaign::ConditionsSummary s;
  s.blocks = 3;
  s.duration_seconds = 15;
  s.calibration_seconds = calibration;
  s.arithmetic_seconds = 0.010;
  s.calibration_spread = spread;
  s.load_average = 1.0;
  s.other_cpu = other;
  s.steal = steal;
  return s;
}

TEST(ConditionsVerdict, TheSameConditionsAreComparable) {
  // 0.0209 / 0.0200 = 1.045, within 1.1; other CPU 0.3 against 0.1: 0.2 apart, within 0.25.
  EXPECT_TRUE(conditions_differences(summary(0.0200, 0.1), summary(0.0209, 0.3), 1.1,
                                     ConditionsScope::whole_sets)
                  .empty());
}

TEST(ConditionsVerdict, EachRuleNamesItsFigures) {
  // 0.0230 / 0.0200 = 1.15 > 1.1.
  auto reasons = conditions_differences(summary(0.0200, 0.0), summary(0.0230, 0.0), 1.1,
                                        ConditionsScope::whole_sets);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_EQ(reasons[0],
            "the objective calibration took 1.15 times as long in NEW (23 ms) as in BASE (20 ms), "
            "beyond the time ratio 1.1");
  // 0.0180 / 0.0200 = 0.9 < 1 / 1.1 = 0.909: faster counts as well.
  EXPECT_EQ(conditions_differences(summary(0.0200, 0.0), summary(0.0180, 0.0), 1.1,
                                   ConditionsScope::whole_sets)
                .size(),
            1u);
  // One busy core more: 1 against 0.
  reasons = conditions_differences(summary(0.0200, 0.0), summary(0.0200, 1.0), 1.1,
                                   ConditionsScope::whole_sets);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_EQ(reasons[0],
            "other processes kept busy 1 core in NEW and 0 cores in BASE, apart by more than "
            "0.25 cores");
  // Steal 0.15 apart > 0.1.
  reasons = conditions_differences(summary(0.0200, 0.0, 0.0), summary(0.0200, 0.0, 0.15), 1.1,
                                   ConditionsScope::whole_sets);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_NE(reasons[0].find("the hypervisor stole 0.15 cores in NEW"), std::string::npos)
      << reasons[0];
}

// A pair's blocks are judged by their load alone: a calibration 1.5 times BASE's is said for
// whole sets, not for a pair; one busy core more is said for both.
TEST(ConditionsVerdict, APairIsJudgedByItsLoad) {
  const auto base = summary(0.0200, 0.0), slower = summary(0.0300, 0.0),
             busy = summary(0.0200, 1.0);
  EXPECT_EQ(conditions_differences(base, slower, 1.1, ConditionsScope::whole_sets).size(), 1u);
  EXPECT_TRUE(conditions_differences(base, slower, 1.1, ConditionsScope::pair).empty());
  EXPECT_EQ(conditions_differences(base, busy, 1.1, ConditionsScope::pair).size(), 1u);
}

// A set whose own calibrations varied 1.5-fold: its machine's speed moves more than the 10 %
// to be found, so its times are not compared (whole sets; a pair's few blocks are not judged so).
TEST(ConditionsVerdict, AMachineWhoseSpeedMovesWithinARunIsSaid) {
  const auto steady = summary(0.0200, 0.0), moving = summary(0.0200, 0.0, 0.0, 1.5);
  const auto reasons = conditions_differences(steady, moving, 1.1, ConditionsScope::whole_sets);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_EQ(reasons[0],
            "NEW's calibration varied 1.5-fold within its run, beyond the time ratio 1.1: the "
            "machine's speed changes more than the differences to be found");
  EXPECT_TRUE(conditions_differences(steady, moving, 1.1, ConditionsScope::pair).empty());
}

TEST(ConditionsVerdict, MissingConditionsOrFiguresAreSaid) {
  campaign::ConditionsSummary none;
  const auto reasons = conditions_differences(none, summary(0.02, 0.0), 1.1, ConditionsScope::pair);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_EQ(reasons[0], "BASE has no recorded conditions");
  // Unknown load (no /proc) leaves the load rules out.
  EXPECT_TRUE(conditions_differences(summary(0.02, NAN, NAN), summary(0.02, 3.0, 1.0), 1.1,
                                     ConditionsScope::pair)
                  .empty());
}

}  // namespace
}  // namespace gfo::report
