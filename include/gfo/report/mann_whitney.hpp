// The two-sided Mann-Whitney U test (Wilcoxon rank-sum test) of two independent samples, and
// the Holm-Bonferroni correction for a family of tests. compare uses them to tell a change in a
// measure (best value, evaluations to a target, seconds) from noise.
//
// Contract:
// - Values are ranked together, ties get their average rank (+infinity ranks last and ties
//   with itself: an unsolved target is the worst outcome). NaN is refused: it has no rank.
// - tie_tolerance (relative, >= 0): two finite values a, b tie when
//   |a - b| <= tie_tolerance * max(|a|, |b|). The sorted values are cut into tie groups, each
//   holding the values within tolerance of its smallest one; 0 ties equal values only. The
//   last bits of a deterministic solver's result, which change with the instruction set or
//   the compiler, are then no evidence of a shift.
// - u_first is U of the first sample: the number of pairs (a_i, b_j) with a_i > b_j, ties
//   counting one half (the statistic scipy.stats.mannwhitneyu reports).
// - exact: the null distribution of U counted over all C(n1 + n2, n1) rankings (only valid
//   without ties); asymptotic: the normal approximation with the tie correction of the
//   variance and a continuity correction of 1/2, as scipy's method="asymptotic" with
//   use_continuity=True. auto takes exact when there are no ties and n1 * n2 <= 2500.
//   The asymptotic p is never below minimum_p_value(n1, n2): no ranking of the samples gives
//   a smaller one under the permutation null, and the normal approximation undercuts it for
//   small tied samples (3 against 3, every value of each tied: 0.047 instead of 0.1).
// - p is two-sided: 2 * P(U >= max(U1, U2)) under the null, at most 1. A sample with no
//   values gives p = 1 (nothing to test), as do samples all equal.
#pragma once

#include <span>
#include <string_view>
#include <vector>

namespace gfo::report {

enum class MannWhitneyMethod { auto_select, exact, asymptotic };

struct MannWhitneyResult {
  double u_first = 0.0;                                 // U of the first sample
  double p_value = 1.0;                                 // two-sided
  MannWhitneyMethod method = MannWhitneyMethod::exact;  // the one used (never auto_select)
  bool ties = false;
  // P(a > b) + P(a = b) / 2 estimated from the samples, u_first / (n1 n2): above 1/2 when the
  // first sample tends to be larger (0.5 for empty samples).
  double probability_first_larger = 0.5;
};

// Throws std::invalid_argument for a NaN value, for method exact with ties, or for a
// tie_tolerance that is negative or not finite.
MannWhitneyResult mann_whitney_u(std::span<const double> first, std::span<const double> second,
                                 MannWhitneyMethod method = MannWhitneyMethod::auto_select,
                                 double tie_tolerance = 0.0);

// Whether a and b tie at `tie_tolerance` (see the contract): equal, or both finite and
// |a - b| <= tie_tolerance * max(|a|, |b|).
bool tied(double a, double b, double tie_tolerance);

// The smallest two-sided p-value the test can give at sample sizes n1, n2, whatever the
// values: 2 / C(n1 + n2, n1) (complete separation, one ranking of C(n1 + n2, n1)), at most 1;
// 1 when a sample is empty. A family of k tests corrected by Holm can only reject a
// hypothesis whose k * minimum_p_value(n1, n2) <= alpha.
double minimum_p_value(std::size_t n1, std::size_t n2);

std::string_view to_string(MannWhitneyMethod method);

// Holm's step-down adjusted p-values (Holm 1979): the i-th smallest p times (m - i + 1), made
// monotone and capped at 1. A test is significant at level alpha after correction when its
// adjusted p-value is <= alpha; this controls the family-wise error rate at alpha.
std::vector<double> holm_adjust(std::span<const double> p_values);

}  // namespace gfo::report
