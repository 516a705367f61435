// Paired differences: the Wilcoxon signed-rank test and the Hodges-Lehmann estimate of their
// centre with its confidence interval, as compare-builds applies them to the log ratios of two
// builds' times on the same trials (Hollander, Wolfe and Chicken, Nonparametric Statistical
// Methods, 3rd ed., sections 3.1-3.3; the definitions of R's wilcox.test).
//
// Contract:
// - Zero differences are dropped from the test (Wilcoxon's treatment) but kept in the estimate.
//   |d| are ranked with average ranks for ties (within a relative tie_tolerance); W+ is the sum
//   of the ranks of the positive differences.
// - Exact when at most kExactLimit non-zero differences and no ties: the two-sided p is
//   min(1, 2 min(P(W+ <= w), P(W+ >= w))) under the null distribution of W+ (every sign equally
//   likely). Otherwise the normal approximation with the tie correction of the variance and a
//   continuity correction of 0.5.
// - The estimate is the median of the n(n + 1) / 2 Walsh averages (d_i + d_j) / 2, i <= j. The
//   interval at confidence 1 - alpha takes the Walsh averages of ranks k and M + 1 - k (M of
//   them, sorted): exact, k is the smallest w with P(W+ <= w) >= alpha / 2 under the null
//   distribution (at least 1; the achieved confidence is then 1 - 2 P(W+ <= k - 1)); otherwise
//   k = floor(M / 2 - z sqrt(n(n + 1)(2n + 1) / 24)), at least 1, with z the normal quantile.
#pragma once

#include <cstddef>
#include <vector>

namespace gfo::report {

inline constexpr std::size_t kExactLimit = 50;

struct SignedRankResult {
  std::size_t n = 0;                // differences given
  std::size_t nonzero = 0;          // used by the test
  double w_plus = 0.0;              // sum of the ranks of the positive differences
  bool exact = false;               // the exact null distribution, else the normal approximation
  double p_value = 1.0;             // two-sided
  double estimate = 0.0;            // Hodges-Lehmann: median of the Walsh averages
  double lower = 0.0, upper = 0.0;  // the interval of the estimate
  double confidence = 0.0;          // achieved: exact, or the nominal 1 - alpha
};

// The test and interval of `differences` at confidence 1 - alpha; n = 0 gives p = 1 and NaN
// estimates.
SignedRankResult signed_rank(const std::vector<double>& differences, double alpha = 0.05,
                             double tie_tolerance = 0.0);

// The smallest p the exact test can give at n non-zero differences: 2 / 2^n (capped at 1).
double signed_rank_minimum_p(std::size_t n);

}  // namespace gfo::report
