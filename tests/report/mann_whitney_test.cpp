// Mann-Whitney U p-values against values published outside gfobench: the examples of
// scipy.stats.mannwhitneyu's documentation and scipy's own test suite (whose heavily tied case
// was checked there against R's wilcox.test), and Holm's correction against its definition
// worked by hand.
#include <gfo/report/mann_whitney.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace gfo::report {
namespace {

// scipy.stats.mannwhitneyu docstring (scipy 1.9 to 1.14), after Shier, "Statistics: 2.3 The
// Mann-Whitney U Test", Mathematics Learning Support Centre, 2004: diagnosis ages.
const std::vector<double> kMales = {19, 22, 16, 29, 24};
const std::vector<double> kFemales = {20, 11, 17, 12};

TEST(MannWhitney, ScipyDocumentationExactExample) {
  const auto r = mann_whitney_u(kMales, kFemales, MannWhitneyMethod::exact);
  EXPECT_DOUBLE_EQ(r.u_first, 17.0);                  // "print(U1) -> 17.0"
  EXPECT_NEAR(r.p_value, 0.1111111111111111, 1e-15);  // "print(p) -> 0.1111111111111111"
  EXPECT_EQ(r.method, MannWhitneyMethod::exact);
  EXPECT_FALSE(r.ties);
}

TEST(MannWhitney, ScipyDocumentationAsymptoticExample) {
  const auto r = mann_whitney_u(kMales, kFemales, MannWhitneyMethod::asymptotic);
  EXPECT_NEAR(r.p_value, 0.11134688653314041, 1e-14);  // method="asymptotic"
}

TEST(MannWhitney, SwappingTheSamplesMirrorsU) {
  const auto r = mann_whitney_u(kFemales, kMales, MannWhitneyMethod::exact);
  EXPECT_DOUBLE_EQ(r.u_first, 3.0);  // "U2 = nx*ny - U1 -> 3.0" in the same docstring
  EXPECT_NEAR(r.p_value, 0.1111111111111111, 1e-15);
  EXPECT_LT(r.probability_first_larger, 0.5);
}

// R's ?wilcox.test example (Hollander and Wolfe 1973, p. 69f): permeability constants.
// wilcox.test(x, y, alternative = "g") prints W = 35, p-value = 0.1272 (exact); two-sided is
// twice that.
TEST(MannWhitney, RDocumentationExactExample) {
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const auto r = mann_whitney_u(x, y);
  EXPECT_EQ(r.method, MannWhitneyMethod::exact);
  EXPECT_DOUBLE_EQ(r.u_first, 35.0);
  EXPECT_NEAR(r.p_value, 2 * 0.1272, 2e-4);
}

TEST(MannWhitney, AutoUsesExactWithoutTies) {
  EXPECT_EQ(mann_whitney_u(kMales, kFemales).method, MannWhitneyMethod::exact);
}

// Complete separation of 3 and 3: 2 / C(6, 3) = 0.1 two-sided, the smallest p possible.
TEST(MannWhitney, CompleteSeparationOfThreeAndThree) {
  const auto r = mann_whitney_u(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
  EXPECT_DOUBLE_EQ(r.u_first, 0.0);
  EXPECT_NEAR(r.p_value, 0.1, 1e-15);
}

// scipy/stats/tests/test_mstats_basic.py / test_stats.py, class TestMannWhitneyU, X and Y.
const std::vector<double> kX = {
    19.8958398126694, 19.5452691647182, 19.0577309166425, 21.716543054589,  20.3269502208702,
    20.0009273294025, 19.3440043632957, 20.4216806548105, 19.0649894736528, 18.7808043120398,
    19.3680942943298, 19.4848044069953, 20.7514611265663, 19.0894948874598, 19.4975522356628,
    18.9971170734274, 20.3239606288208, 20.6921298083835, 19.0724259532507, 18.9825187935021,
    19.5144462609601, 19.8256857844223, 20.5174677102032, 21.1122407995892, 17.9490854922535,
    18.2847521114727, 20.1072217648826, 18.6439891962179, 20.4970638083542, 19.5567594734914};
const std::vector<double> kY = {
    19.2790668029091, 16.993808441865,  18.5416338448258, 17.2634018833575, 19.1577183624616,
    18.5119655377495, 18.6068455037221, 18.8358343362655, 19.0366413269742, 18.1135025515417,
    19.2201873866958, 17.8344909022841, 18.2894380745856, 18.6661374133922, 19.9688601693252,
    16.0672254617636, 19.00596360572,   19.201561539032,  19.0487501090183, 19.0847908674356};

TEST(MannWhitney, ScipyTestSuiteTwoSidedAsymptotic) {
  const auto r = mann_whitney_u(kX, kY, MannWhitneyMethod::asymptotic);
  EXPECT_DOUBLE_EQ(r.u_first, 498.0);
  EXPECT_NEAR(r.p_value, 9.188326533255e-05, 9.188326533255e-05 * 1e-10);
  const auto swapped = mann_whitney_u(kY, kX, MannWhitneyMethod::asymptotic);
  EXPECT_DOUBLE_EQ(swapped.u_first, 102.0);
  EXPECT_DOUBLE_EQ(swapped.p_value, r.p_value);
}

// The exact distribution at 30 x 20 cannot be far from the normal one at |z| ~ 3.9; a sanity
// bound rather than a published value, to exercise the exact counts at a size where a naive
// count of C(50, 20) rankings would overflow 32-bit integers.
TEST(MannWhitney, ExactAgreesWithAsymptoticForLargerSamples) {
  const auto exact = mann_whitney_u(kX, kY, MannWhitneyMethod::exact);
  EXPECT_GT(exact.p_value, 0.3 * 9.188326533255e-05);
  EXPECT_LT(exact.p_value, 3.0 * 9.188326533255e-05);
}

// scipy's test_mannwhitneyu_ones (gh-1428): heavily tied counts, p-value from R's wilcox.test.
TEST(MannWhitney, HeavyTiesAgainstR) {
  // x: 244 values, 1 except a few 2s and one 3; y: 158 values.
  const std::vector<double> x = {
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 2., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 2., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 2., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 2.,
      1., 1., 1., 1., 2., 1., 1., 2., 1., 1., 2., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 2., 1., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 2., 1., 1., 1., 1., 1., 1., 1., 1., 1., 2., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 3., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1.};
  const std::vector<double> y = {
      1., 1., 1., 1., 1., 1., 1., 2., 1., 2., 1., 1., 1., 1., 2., 1., 1., 1., 2., 1., 1., 1., 1.,
      1., 2., 1., 1., 3., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 2., 1., 2., 1., 1., 1., 1., 1.,
      1., 2., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 2., 1., 1., 1., 1., 1.,
      2., 2., 1., 1., 2., 1., 1., 2., 1., 2., 1., 1., 1., 1., 2., 2., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 2., 1., 1., 1., 1., 1., 2., 2., 2., 1., 1., 1., 1., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 1., 2., 1., 1., 2., 1., 1., 1., 1., 2., 1., 1., 1.,
      1., 1., 1., 1., 1., 1., 1., 1., 1., 2., 1., 1., 1., 2., 1., 1., 1., 1., 1., 1.};
  const auto r = mann_whitney_u(x, y);
  EXPECT_TRUE(r.ties);
  EXPECT_EQ(r.method, MannWhitneyMethod::asymptotic);
  EXPECT_DOUBLE_EQ(r.u_first, 16980.5);
  EXPECT_NEAR(r.p_value, 5.642865531266e-5, 5.642865531266e-5 * 1e-7);
  EXPECT_THROW(mann_whitney_u(x, y, MannWhitneyMethod::exact), std::invalid_argument);
}

TEST(MannWhitney, IdenticalSamplesGiveOne) {
  const std::vector<double> a = {1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(mann_whitney_u(a, a).p_value, 1.0);
  const std::vector<double> constant(6, 7.0);
  EXPECT_DOUBLE_EQ(mann_whitney_u(constant, constant).p_value, 1.0);
}

TEST(MannWhitney, InfinityRanksLastAndNaNIsRefused) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> unsolved(4, inf);
  const std::vector<double> solved = {10, 20, 30, 40};
  EXPECT_DOUBLE_EQ(mann_whitney_u(unsolved, solved).u_first, 16.0);
  const std::vector<double> with_nan = {1.0, std::nan("")};
  EXPECT_THROW(mann_whitney_u(with_nan, solved), std::invalid_argument);
}

// The smallest two-sided p at n1, n2 is 2 / C(n1 + n2, n1), worked by hand: C(6, 3) = 20,
// C(10, 5) = 252, C(11, 4) = 330, C(20, 10) = 184756, C(4, 1) = 4; 2 / C(2, 1) = 1.
TEST(MannWhitney, MinimumPValueFromItsDefinition) {
  EXPECT_NEAR(minimum_p_value(3, 3), 2.0 / 20.0, 1e-17);
  EXPECT_NEAR(minimum_p_value(5, 5), 2.0 / 252.0, 1e-17);
  EXPECT_NEAR(minimum_p_value(4, 7), 2.0 / 330.0, 1e-17);
  EXPECT_NEAR(minimum_p_value(7, 4), 2.0 / 330.0, 1e-17);
  EXPECT_NEAR(minimum_p_value(10, 10), 2.0 / 184756.0, 1e-20);
  EXPECT_NEAR(minimum_p_value(1, 3), 0.5, 1e-17);
  EXPECT_DOUBLE_EQ(minimum_p_value(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(minimum_p_value(0, 5), 1.0);
  // It is what the exact test gives at complete separation, through its own counts.
  for (std::size_t n1 : {2u, 3u, 5u, 8u})
    for (std::size_t n2 : {2u, 4u, 9u}) {
      std::vector<double> low(n1), high(n2);
      for (std::size_t i = 0; i < n1; ++i)
        low[i] = static_cast<double>(i);
      for (std::size_t i = 0; i < n2; ++i)
        high[i] = 100.0 + static_cast<double>(i);
      EXPECT_NEAR(mann_whitney_u(low, high, MannWhitneyMethod::exact).p_value,
                  minimum_p_value(n1, n2), 1e-12 * minimum_p_value(n1, n2))
          << n1 << " x " << n2;
    }
}

// scipy.stats.mannwhitneyu([1, 1, 1], [0, 0, 0], method="asymptotic") gives
// p = 0.04685417760387376, below the 0.1 no ranking of 3 against 3 can go under: the
// approximation is held at that floor.
TEST(MannWhitney, AsymptoticNeverBelowTheSmallestPossible) {
  const std::vector<double> ones(3, 1.0), zeros(3, 0.0);
  const auto r = mann_whitney_u(ones, zeros, MannWhitneyMethod::asymptotic);
  EXPECT_DOUBLE_EQ(r.u_first, 9.0);
  EXPECT_NEAR(r.p_value, 0.1, 1e-15);
  EXPECT_EQ(r.method, MannWhitneyMethod::asymptotic);
}

TEST(MannWhitney, TieTolerance) {
  const std::vector<double> a = {1.0, 2.0, 3.0};
  std::vector<double> b = a;
  for (double& v : b)
    v = std::nextafter(v, 10.0);
  EXPECT_FALSE(mann_whitney_u(a, b).ties);
  const auto tolerant = mann_whitney_u(a, b, MannWhitneyMethod::auto_select, 1e-12);
  EXPECT_TRUE(tolerant.ties);
  EXPECT_DOUBLE_EQ(tolerant.u_first, 4.5);  // every pair tied: n1 n2 / 2
  EXPECT_DOUBLE_EQ(tolerant.p_value, 1.0);
  EXPECT_TRUE(tied(1.0, 1.0 + 1e-13, 1e-12));
  EXPECT_FALSE(tied(1.0, 1.0 + 1e-11, 1e-12));
  EXPECT_FALSE(tied(0.0, 1e-300, 1e-12));  // relative: nothing ties with 0 but 0
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(tied(inf, inf, 1e-12));
  EXPECT_FALSE(tied(1e300, inf, 1e-12));
  EXPECT_THROW(mann_whitney_u(a, b, MannWhitneyMethod::auto_select, -1.0), std::invalid_argument);
}

// Holm (1979) by hand: p = (0.01, 0.04, 0.03, 0.005), m = 4. Sorted 0.005, 0.01, 0.03, 0.04
// scaled by 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04 -> monotone 0.02, 0.03, 0.06, 0.06.
TEST(Holm, StepDownByHand) {
  const std::vector<double> p = {0.01, 0.04, 0.03, 0.005};
  const auto adjusted = holm_adjust(p);
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-15);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(holm_adjust(std::vector<double>{0.6, 0.7})[1], 1.0);  // capped
}

}  // namespace
}  // namespace gfo::report
