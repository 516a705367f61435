// The Wilcoxon signed-rank test and the Hodges-Lehmann interval (paired.hpp) on small made-up
// samples worked by hand: the exact null distribution counts the subsets of {1..n} by their sum,
// and scipy.stats.wilcoxon (SciPy 1.10) gives the same p-values.
#include <gfo/report/paired.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gfo::report {
namespace {

// Six differences, one negative: |d| ranks 1 (the -0.05) to 6, W+ = 2 + 3 + 4 + 5 + 6 = 20.
// Of the 64 sign patterns only {1..6} (21) and {2..6} (20) reach 20: P(W+ >= 20) = 2/64, two-sided
// p = 4/64 = 0.0625. The 21 Walsh averages have median 0.175 (0.1 + 0.25 and 0.2 + 0.15, halved).
// For the 95 % interval, P(W+ <= 0) = 1/64 < 0.025 <= P(W+ <= 1) = 2/64: k = 1, the interval is
// the smallest and largest Walsh averages, -0.05 and 0.3, at confidence 1 - 2/64.
TEST(SignedRank, SixDifferencesExactly) {
  const SignedRankResult r = signed_rank({0.1, 0.2, -0.05, 0.3, 0.15, 0.25});
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.nonzero, 6u);
  EXPECT_DOUBLE_EQ(r.w_plus, 20.0);
  EXPECT_DOUBLE_EQ(r.p_value, 0.0625);
  EXPECT_NEAR(r.estimate, 0.175, 1e-15);
  EXPECT_DOUBLE_EQ(r.lower, -0.05);
  EXPECT_DOUBLE_EQ(r.upper, 0.3);
  EXPECT_DOUBLE_EQ(r.confidence, 1.0 - 2.0 / 64.0);
}

// Ten differences, two negative with |d| ranks 1 and 4: W+ = 55 - 5 = 50, and the 10 patterns
// with a sum <= 5 give p = 2 * 10/1024 = 0.01953125. Counting subsets: P(W+ <= 8) = 25/1024 <
// 0.025 <= P(W+ <= 9) = 33/1024, so k = 9: the 9th and 47th of the 55 Walsh averages, 0.05 and
// 0.36, at confidence 1 - 2 * 25/1024.
TEST(SignedRank, TenDifferencesExactly) {
  const SignedRankResult r =
      signed_rank({0.31, -0.12, 0.05, 0.44, 0.27, 0.18, -0.03, 0.52, 0.09, 0.36});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.w_plus, 50.0);
  EXPECT_DOUBLE_EQ(r.p_value, 0.01953125);
  EXPECT_NEAR(r.lower, 0.05, 1e-15);
  EXPECT_NEAR(r.upper, 0.36, 1e-15);
  EXPECT_DOUBLE_EQ(r.confidence, 1.0 - 50.0 / 1024.0);
}

// Twelve differences with ties: |d| 0.1 three times (ranks 1-3, average 2), 0.2 three times
// (average 5), 0.3 four times (average 8.5), 0.4 (11), 0.5 (12). Negative: -0.2, -0.1, -0.3, so
// W- = 5 + 2 + 8.5 = 15.5 and W+ = 78 - 15.5 = 62.5. Mean 39; variance 12 * 13 * 25 / 24 minus
// the ties' (24 + 24 + 60) / 48: 162.5 - 2.25 = 160.25; z = (23.5 - 0.5) / sqrt(160.25) and
// p = erfc(z / sqrt(2)) = 0.069233841 (scipy: 0.06923384137521318).
TEST(SignedRank, TiesUseTheNormalApproximation) {
  const SignedRankResult r =
      signed_rank({0.1, 0.1, -0.2, 0.3, 0.3, 0.3, -0.1, 0.4, 0.5, 0.2, 0.2, -0.3});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.w_plus, 62.5);
  EXPECT_NEAR(r.p_value, std::erfc(23.0 / std::sqrt(160.25) / std::sqrt(2.0)), 1e-15);
  EXPECT_NEAR(r.p_value, 0.06923384137521318, 1e-12);
  EXPECT_LE(r.lower, r.estimate);
  EXPECT_GE(r.upper, r.estimate);
}

// Zeros leave the test (Wilcoxon's treatment) but stay in the estimate; all zeros: p = 1.
TEST(SignedRank, ZerosAndEmptySamples) {
  const SignedRankResult zeros = signed_rank({0.0, 0.0, 0.0});
  EXPECT_EQ(zeros.nonzero, 0u);
  EXPECT_DOUBLE_EQ(zeros.p_value, 1.0);
  EXPECT_DOUBLE_EQ(zeros.estimate, 0.0);
  const SignedRankResult none = signed_rank({});
  EXPECT_DOUBLE_EQ(none.p_value, 1.0);
  EXPECT_TRUE(std::isnan(none.estimate));
  EXPECT_DOUBLE_EQ(signed_rank_minimum_p(6), 2.0 / 64.0);
  EXPECT_DOUBLE_EQ(signed_rank_minimum_p(0), 1.0);
}

// A shift of every difference shifts the estimate and the interval by the same amount.
TEST(SignedRank, TheEstimateFollowsAShift) {
  std::vector<double> d = {0.31, -0.12, 0.05, 0.44, 0.27, 0.18, -0.03, 0.52, 0.09, 0.36};
  const SignedRankResult a = signed_rank(d);
  for (auto& x : d)
    x += 1.0;
  const SignedRankResult b = signed_rank(d);
  EXPECT_NEAR(b.estimate - a.estimate, 1.0, 1e-12);
  EXPECT_NEAR(b.lower - a.lower, 1.0, 1e-12);
  EXPECT_NEAR(b.upper - a.upper, 1.0, 1e-12);
}

}  // namespace
}  // namespace gfo::report
