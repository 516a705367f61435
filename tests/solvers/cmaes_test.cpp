// CMA-ES against its published definition and behaviour: the tutorial's parameter formulas,
// pycma's box transformation, and the numbers of evaluations CMA-ES is known to need on the
// sphere, an ill-conditioned ellipsoid, Rosenbrock's function and (with restarts) Rastrigin's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <gfo/problems/registry.hpp>
#include <gfo/solvers/cmaes.hpp>
#include <gfo/solvers/registry.hpp>

#include "identical_runs.hpp"

namespace gfo {
namespace {

RunResult run(const Problem& problem, const ParameterMap& options, std::uint64_t budget,
              std::uint64_t seed, std::optional<double> target = {}) {
  const auto solver = make_solver("cmaes", options);
  RunOptions run_options;
  run_options.budget = budget;
  run_options.seed = seed;
  run_options.target = target;
  return solve(problem, *solver, run_options);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t m = values.size() / 2;
  return values.size() % 2 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

// Evaluations to reach f <= 1e-8 in a single run (no restarts), for seeds 1..count; a run that
// misses the target counts as its whole budget.
std::vector<double> evaluations_to_1e_8(const Problem& problem, std::uint64_t budget, int count,
                                        const ParameterMap& options = {{"restarts", "none"}}) {
  std::vector<double> evaluations;
  for (int seed = 1; seed <= count; ++seed) {
    const RunResult result = run(problem, options, budget, static_cast<std::uint64_t>(seed), 1e-8);
    EXPECT_NE(result.termination, Termination::failed) << result.message;
    evaluations.push_back(result.termination == Termination::target_reached
                              ? static_cast<double>(result.evaluations)
                              : static_cast<double>(budget));
  }
  return evaluations;
}

// f(x) = sum 10^(6 (i - 1) / (n - 1)) x_i^2 on [-5, 5]^n: condition number 1e6, as BBOB's f2
// without its shift and oscillation.
Problem ellipsoid(std::size_t n) {
  Problem problem;
  problem.id = "ellipsoid-" + std::to_string(n);
  problem.variables = plain_variables(n);
  problem.lower.assign(n, -5.0);
  problem.upper.assign(n, 5.0);
  problem.objective = [n](std::span<const double> x) {
    double f = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      f += std::pow(1e6, double(i) / double(n - 1)) * x[i] * x[i];
    return f;
  };
  return problem;
}

TEST(CmaesParameters, AreTheTutorialsDefaultsInTenDimensions) {
  // Table 1 of Hansen's tutorial evaluated by hand for n = 10: lambda = 4 + floor(3 ln 10) = 10,
  // mu = 5, w'_i = ln(5.5) - ln(i).
  const cmaes::Parameters p = cmaes::make_parameters(10, 0, 0.1);
  EXPECT_EQ(p.lambda, 10u);
  EXPECT_EQ(p.mu, 5u);
  const double raw[] = {std::log(5.5), std::log(5.5 / 2), std::log(5.5 / 3), std::log(5.5 / 4),
                        std::log(5.5 / 5)};
  const double sum = std::accumulate(std::begin(raw), std::end(raw), 0.0);
  double sum_squares = 0.0;
  ASSERT_EQ(p.weights.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(p.weights[i], raw[i] / sum, 1e-15);
    sum_squares += (raw[i] / sum) * (raw[i] / sum);
  }
  const double mueff = 1.0 / sum_squares;
  EXPECT_NEAR(mueff, 3.1672, 1e-4);  // the tutorial's "mueff ~ 3.2 for n = 10"
  EXPECT_NEAR(p.mueff, mueff, 1e-12);
  EXPECT_NEAR(p.c_sigma, (mueff + 2) / (10 + mueff + 5), 1e-15);
  EXPECT_NEAR(p.d_sigma, 1 + p.c_sigma, 1e-15);  // sqrt((mueff - 1) / 11) < 1
  EXPECT_NEAR(p.c_c, (4 + mueff / 10) / (14 + 2 * mueff / 10), 1e-15);
  EXPECT_NEAR(p.c_1, 2 / (11.3 * 11.3 + mueff), 1e-15);
  EXPECT_NEAR(p.c_mu, 2 * (0.25 + mueff + 1 / mueff - 2) / (144 + mueff), 1e-15);
  EXPECT_NEAR(p.chi_n, std::sqrt(10.0) * (1 - 1 / 40.0 + 1 / 2100.0), 1e-15);
  EXPECT_EQ(p.eigen_gap, 1u);  // the tutorial's 1 / (10 n (c_1 + c_mu)) = 0.26
  EXPECT_EQ(cmaes::make_parameters(10, 0, 2.0).eigen_gap, 5u);  // 2 / (n (c_1 + c_mu)) = 5.2
  EXPECT_EQ(p.history_length, 40u);                             // 10 + ceil(30 * 10 / 10)
}

TEST(CmaesParameters, PostponeTheEigendecompositionInHighDimensions) {
  // n = 200: lambda = 4 + floor(3 ln 200) = 19, mu = 9; the tutorial's gap is several generations.
  const cmaes::Parameters p = cmaes::make_parameters(200, 0, 0.1);
  EXPECT_EQ(p.lambda, 19u);
  EXPECT_EQ(p.mu, 9u);
  const double gap = std::floor(1.0 / (10.0 * 200 * (p.c_1 + p.c_mu)));
  EXPECT_GE(gap, 2.0);
  EXPECT_EQ(p.eigen_gap, static_cast<std::size_t>(gap));
  // A given population is kept; odd lambda gives mu = floor(lambda / 2).
  EXPECT_EQ(cmaes::make_parameters(10, 41, 0.1).mu, 20u);
}

TEST(CmaesBoxTransformation, IsPycmasLinearQuadraticPeriodicMap) {
  const double a = cmaes::kBoundMargin;
  // Identity away from the bounds.
  for (const double y : {a, 0.1, 0.5, 0.9, 1 - a})
    EXPECT_EQ(cmaes::to_unit_box(y), y);
  // The quadratic margins reach the bounds exactly and join the identity with slope 1.
  EXPECT_EQ(cmaes::to_unit_box(-a), 0.0);
  EXPECT_EQ(cmaes::to_unit_box(1 + a), 1.0);
  EXPECT_NEAR(cmaes::to_unit_box(0.0), a / 4, 1e-15);  // (0 + a)^2 / (4 a)
  const double h = 1e-6;
  EXPECT_NEAR((cmaes::to_unit_box(a) - cmaes::to_unit_box(a - h)) / h, 1.0, 1e-4);
  EXPECT_NEAR((cmaes::to_unit_box(1 - a + h) - cmaes::to_unit_box(1 - a)) / h, 1.0, 1e-4);
  // Mirrored beyond the margins, periodic with period 2 (1 + 2 a), in [0, 1] for any input.
  const double period = 2 * (1 + 2 * a);
  for (const double y : {-0.3, 0.02, 0.37, 0.97, 1.2}) {
    EXPECT_NEAR(cmaes::to_unit_box(-2 * a - y), cmaes::to_unit_box(y), 1e-12) << y;
    EXPECT_NEAR(cmaes::to_unit_box(2 * (1 + a) - y), cmaes::to_unit_box(y), 1e-12) << y;
    EXPECT_NEAR(cmaes::to_unit_box(y + 7 * period), cmaes::to_unit_box(y), 1e-12) << y;
    EXPECT_NEAR(cmaes::to_unit_box(y - 3 * period), cmaes::to_unit_box(y), 1e-12) << y;
  }
  for (const double y : {-1e300, -1e19, -123.456, 1e15 + 0.3, 1e300}) {
    const double u = cmaes::to_unit_box(y);
    EXPECT_TRUE(u >= 0.0 && u <= 1.0) << y << " -> " << u;
  }
  // The inverse used for the initial mean.
  for (const double u : {0.0, 1e-4, 0.03, a, 0.5, 0.96, 1 - 1e-9, 1.0})
    EXPECT_NEAR(cmaes::to_unit_box(cmaes::from_unit_box(u)), u, 1e-15) << u;
}

TEST(CmaesParameters, NegativeWeightsAreTheTutorialsForTheActiveUpdate) {
  // The tutorial's eqs. (50)-(53) by hand for n = 10, lambda = 10: w'_i = ln(5.5) - ln(i) for
  // i = 6..10, scaled so that their magnitudes sum to min(alpha_mu^-, alpha_mueff^-,
  // alpha_posdef^-); in 10-D the smallest is alpha_mu^- = 1 + c_1 / c_mu.
  const cmaes::Parameters p = cmaes::make_parameters(10, 0, 2.0);
  ASSERT_EQ(p.negative_weights.size(), 5u);
  double raw_sum = 0.0, raw_squares = 0.0;
  for (int i = 6; i <= 10; ++i) {
    raw_sum += std::log(5.5 / i);
    raw_squares += std::log(5.5 / i) * std::log(5.5 / i);
  }
  const double mueff_minus = raw_sum * raw_sum / raw_squares;
  const double alpha_mu = 1 + p.c_1 / p.c_mu;
  const double alpha_mueff = 1 + 2 * mueff_minus / (p.mueff + 2);
  const double alpha_posdef = (1 - p.c_1 - p.c_mu) / (10 * p.c_mu);
  const double total = std::min({alpha_mu, alpha_mueff, alpha_posdef});
  EXPECT_EQ(total, alpha_mu);
  double sum = 0.0;
  for (int i = 6; i <= 10; ++i) {
    EXPECT_NEAR(p.negative_weights[i - 6], total * std::log(5.5 / i) / -raw_sum, 1e-15) << i;
    EXPECT_LT(p.negative_weights[i - 6], 0.0);
    sum += p.negative_weights[i - 6];
  }
  EXPECT_NEAR(sum, -total, 1e-14);
  // Odd lambda: the middle weight is zero (ln((lambda + 1) / 2) - ln((lambda + 1) / 2)).
  EXPECT_EQ(cmaes::make_parameters(10, 11, 2.0).negative_weights.front(), 0.0);
}

TEST(CmaesBipop, TheRegimeWithFewerEvaluationsRunsNextAndTheBestOneGetsMore) {
  // Hansen 2009 (budget_ratio 1): the regime that has used fewer evaluations so far runs next;
  // the first run counts to the small regime, so the first restart is a large one.
  EXPECT_FALSE(cmaes::bipop_small_next(1200, 0, false, 1.0));
  EXPECT_TRUE(cmaes::bipop_small_next(1200, 5000, true, 1.0));
  EXPECT_TRUE(cmaes::bipop_small_next(1200, 5000, false, 1.0));
  EXPECT_FALSE(cmaes::bipop_small_next(5000, 5000, false, 1.0));
  // NBIPOP (Loshchilov 2013): the regime that found the best value gets budget_ratio times the
  // other's budget.
  EXPECT_FALSE(cmaes::bipop_small_next(3000, 5000, true, 2.0));  // large found it: 6000 > 5000
  EXPECT_TRUE(cmaes::bipop_small_next(2000, 5000, true, 2.0));
  EXPECT_TRUE(cmaes::bipop_small_next(9000, 5000, false, 2.0));  // small found it: 9000 < 10000
  EXPECT_FALSE(cmaes::bipop_small_next(11000, 5000, false, 2.0));
}

TEST(CmaesBipop, ASmallRunIsHansensDrawOrAtTheGlobalShareADefaultRun) {
  // Hansen 2009: lambda = floor(lambda_def (lambda_large / lambda_def)^(U^2)) and sigma =
  // sigma0 10^(-2 U'), so the medians are lambda_def ratio^(1/4) and sigma0 / 10; with
  // global_share a run is (lambda_def, sigma0) instead with that probability.
  constexpr int kDraws = 20000;
  for (const double share : {0.0, 0.5, 1.0}) {
    Rng rng(11);
    std::vector<double> lambdas, sigmas;
    int defaults = 0;
    for (int i = 0; i < kDraws; ++i) {
      const cmaes::SmallRun run = cmaes::draw_small_run(rng, 10, 1280, 0.2, share);
      ASSERT_GE(run.lambda, 10u);
      ASSERT_LE(run.lambda, 1280u);
      ASSERT_GT(run.sigma, 0.2 / 100);
      ASSERT_LE(run.sigma, 0.2);
      if (run.lambda == 10 && run.sigma == 0.2) {
        ++defaults;
      } else {
        lambdas.push_back(double(run.lambda));
        sigmas.push_back(run.sigma);
      }
    }
    // Three standard deviations of a binomial share.
    EXPECT_NEAR(double(defaults) / kDraws, share, 3 * std::sqrt(0.25 / kDraws)) << share;
    if (share == 1.0) continue;
    EXPECT_NEAR(median(sigmas), 0.02, 0.02 * 0.05) << share;
    EXPECT_NEAR(median(lambdas), std::floor(10 * std::pow(128.0, 0.25)), 1.0) << share;
  }
}

TEST(CmaesStopRules, WorseThanBestIsTolFunRelativeToTheDistanceAboveTheEarlierBest) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(cmaes::worse_than_best(5.0, 1e-9, inf, 0.01));    // the first run: nothing earlier
  EXPECT_FALSE(cmaes::worse_than_best(5.0, 1e-9, 5.0, 0.01));    // as good as the earlier best
  EXPECT_FALSE(cmaes::worse_than_best(4.0, 1e-9, 5.0, 0.01));    // better
  EXPECT_TRUE(cmaes::worse_than_best(6.0, 0.0099, 5.0, 0.01));   // settled 1 above, spread 0.0099
  EXPECT_FALSE(cmaes::worse_than_best(6.0, 0.0101, 5.0, 0.01));  // still spread over 1 / 100 of it
  EXPECT_FALSE(cmaes::worse_than_best(6.0, 0.0, 5.0, 0.0));      // tol_worse = 0: never
}

TEST(Cmaes, ARestartThatSettlesAboveTheBestSoFarEndsEarly) {
  // Gallagher's 101 peaks (BBOB f21) in 10-D: most restarts converge to a peak worse than the one
  // found so far. A run ends by WorseThanBest once its recent values span less than tol_worse of
  // their distance above that best, instead of converging to TolHistFun's 1e-12.
  const Problem problem = make_problem("bbob-f21-10:instance=3");
  const ParameterMap fixed = {
      {"restarts", "ipop"}, {"population_increase", "1"}, {"max_restarts", "12"}};
  ParameterMap converging = fixed;
  converging["tol_worse"] = "0";
  std::uint64_t with_rule = 0, without_rule = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RunResult early = run(problem, fixed, 1000000, seed);
    const RunResult late = run(problem, converging, 1000000, seed);
    EXPECT_EQ(late.message.find("WorseThanBest"), std::string::npos) << late.message;
    with_rule += early.evaluations;
    without_rule += late.evaluations;
  }
  // Thirteen runs of about 2700 evaluations each without the rule; the worse ones take about 1000.
  EXPECT_LT(double(with_rule), 0.7 * double(without_rule)) << with_rule << " " << without_rule;
}

TEST(Cmaes, TheActiveUpdateKeepsTheCovariancePositiveDefiniteBetweenDecompositions) {
  // The negative terms of the active update are bounded through n / ||C^-1/2 y||^2, which keeps C
  // positive definite only with the C^-1/2 of the C they update. Between two eigendecompositions
  // (every 4th generation here) ||z||^2 is that of an older C; with it, C lost positive
  // definiteness and 6 of these 8 runs on BBOB's f4 (Bueche-Rastrigin) in 3-D ended by
  // ConditionCov within 35 to 455 evaluations. Now every one converges (by TolHistFun, after
  // about a thousand), with postponed decompositions and with one every generation alike.
  const Problem problem = make_problem("bbob-f4-3:instance=5");
  ASSERT_GT(cmaes::make_parameters(3, 0, CmaesOptions{}.lazy_gap).eigen_gap, 1u);
  for (const std::string lazy_gap : {"2", "0"})
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const RunResult result = run(
          problem, {{"restarts", "none"}, {"sigma0", "0.3"}, {"lazy_gap", lazy_gap}}, 100000, seed);
      EXPECT_EQ(result.message.find("ConditionCov"), std::string::npos)
          << "lazy_gap " << lazy_gap << ", seed " << seed << ": " << result.message;
      EXPECT_GT(result.evaluations, 500u) << result.message;
    }
}

TEST(CmaesOptions, RefusesBadValuesByName) {
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::string>>{{"restarts", "sometimes"},
                                                        {"lambda", "1"},
                                                        {"sigma0", "0"},
                                                        {"population_increase", "0.5"},
                                                        {"max_restarts", "-2"},
                                                        {"tol_fun", "-1"},
                                                        {"max_condition", "0.5"},
                                                        {"global_share", "1.5"},
                                                        {"tol_worse", "-0.1"}}) {
    try {
      make_solver("cmaes", {{name, value}});
      ADD_FAILURE() << name << "=" << value << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
    }
  }
  CmaesOptions options;
  options.sigma0 = -1;
  EXPECT_THROW(CmaesOptions::table().validate(options), std::invalid_argument);
}

TEST(Cmaes, SphereTenNeedsTheEvaluationsOfPublishedRuns) {
  // Sphere 10-D, lambda = 10, to f = 1e-8 from a uniform start in [-5.12, 5.12]^10 (f ~ 90):
  // about 1400-2000 evaluations in the tutorial's example runs and BBOB-2009's CMA-ES data on
  // f1 (10-D, target 1e-8). A broken step-size control (no CSA) needs far more, a broken mean
  // update never gets there.
  const std::vector<double> evaluations = evaluations_to_1e_8(make_problem("sphere-10"), 20000, 11);
  const double m = median(evaluations);
  EXPECT_GE(m, 1200.0);
  EXPECT_LE(m, 2200.0);
}

TEST(Cmaes, EllipsoidTenNeedsTheEvaluationsOfPublishedRuns) {
  // Ellipsoid of condition 1e6, 10-D, to 1e-8: roughly 6000-8000 evaluations for CMA-ES with
  // rank-one and rank-mu updates (BBOB-2009, f2 and f10 in 10-D). Without covariance
  // adaptation (an isotropic ES) it would take well over 1e5. The active update is faster on
  // such functions by a factor of 1.2 to 2 (Jastrebski and Arnold 2006; Hansen and Ros 2010,
  // BBOB-2010, f2 and f10).
  const double passive = median(
      evaluations_to_1e_8(ellipsoid(10), 40000, 7, {{"restarts", "none"}, {"active", "false"}}));
  EXPECT_GE(passive, 4500.0);
  EXPECT_LE(passive, 10000.0);
  const double active = median(evaluations_to_1e_8(ellipsoid(10), 40000, 7));
  EXPECT_LE(active, passive / 1.2);
  EXPECT_GE(active, passive / 2.5);
}

TEST(Cmaes, RosenbrockTenReachesOneEMinusEightWithinTwentyThousandEvaluations) {
  // Rosenbrock 10-D (BBOB's f8): CMA-ES needs about 5000-7000 evaluations when it does not stop
  // at the local minimum near x1 = -1 (which happens in some runs; BIPOP's restarts cover it).
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 11; ++seed)
    if (run(make_problem("rosenbrock-10"), {}, 20000, seed, 1e-8).termination ==
        Termination::target_reached)
      ++reached;
  EXPECT_GE(reached, 9);
}

TEST(Cmaes, RestartsSolveRastriginTen) {
  // Rastrigin 10-D is solved reliably only with a population much larger than the default
  // (Hansen and Kern 2004, PPSN); IPOP and BIPOP get there by restarts. BBOB-2009's BIPOP-CMA-ES
  // data on Rastrigin in 10-D (f15) put the cost on the order of 1e5-1e6 evaluations. Without
  // the coordinate search, which solves this separable function by itself (next test).
  for (const std::string restarts : {"ipop", "bipop"}) {
    int reached = 0;
    for (std::uint64_t seed = 1; seed <= 7; ++seed)
      if (run(make_problem("rastrigin-10"),
              {{"restarts", restarts}, {"coordinate_search", "false"}}, 400000, seed, 1e-8)
              .termination == Termination::target_reached)
        ++reached;
    EXPECT_GE(reached, 6) << restarts;
  }
}

TEST(Cmaes, SolvesTheSeparableRastriginsOfBbobByItsCoordinateSearch) {
  // BBOB's f3 (separable Rastrigin) and f4 (Bueche-Rastrigin) in 10-D: 10^10 local minima, and
  // without the coordinate search cmaes reached f_opt + 1e-8 in 3 and 0 of COCO's 15 trials at
  // 1e6 evaluations (the README's BBOB section). After the first run the separability test
  // passes, and the sweeps end at the optimum within a few thousand evaluations.
  for (const int f : {3, 4})
    for (int instance = 1; instance <= 3; ++instance) {
      const Problem problem =
          make_problem("bbob-f" + std::to_string(f) + "-10:instance=" + std::to_string(instance));
      ASSERT_TRUE(problem.best_known.has_value());
      const double target = problem.best_known->value + 1e-8;
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        const RunResult with = run(problem, {}, 30000, seed, target);
        EXPECT_EQ(with.termination, Termination::target_reached)
            << problem.id << ": " << with.message;
        const RunResult without =
            run(problem, {{"coordinate_search", "false"}}, 30000, seed, target);
        EXPECT_NE(without.termination, Termination::target_reached) << problem.id;
      }
    }
}

TEST(Cmaes, OnACoupledFunctionTheCoordinateSearchCostsOnlyItsTest) {
  // BBOB's rotated Rastrigin (f15) in 5-D fails the separability test, which draws from a random
  // stream of its own: the restarts are the runs they would be without it, each 2 n + 1
  // evaluations later (no test point beats the first run's best here).
  const Problem problem = make_problem("bbob-f15-5:instance=1");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RunResult with = run(problem, {{"max_restarts", "4"}}, 1000000, seed);
    const RunResult without =
        run(problem, {{"max_restarts", "4"}, {"coordinate_search", "false"}}, 1000000, seed);
    EXPECT_EQ(with.best_f, without.best_f) << seed;
    EXPECT_EQ(with.evaluations, without.evaluations + 11) << seed;
    EXPECT_EQ(with.message, without.message) << seed;
  }
}

TEST(Cmaes, ReachesAnOptimumOnTheBoundary) {
  // f = sum (x_i - 1) on [1, 2]^5 has its minimum 0 at the lower corner: with either box
  // handling the bound is reached (the penalty's repair puts samples beyond it onto it; the
  // transformation maps a margin onto it) and CMA-ES converges there.
  Problem problem;
  problem.id = "corner-5";
  problem.variables = plain_variables(5);
  problem.lower.assign(5, 1.0);
  problem.upper.assign(5, 2.0);
  problem.objective = [](std::span<const double> x) {
    double f = 0.0;
    for (const double xi : x)
      f += xi - 1.0;
    return f;
  };
  for (const std::string box : {"penalty", "transform"}) {
    const RunResult result = run(problem, {{"box", box}}, 10000, 4, 1e-10);
    EXPECT_EQ(result.termination, Termination::target_reached) << box << ": " << result.message;
  }
}

TEST(Cmaes, VariablesOfVeryDifferentRangesWeighTheSame) {
  // A sphere in box units on a box whose sides run from 1e-3 to 1e6: the scaled coordinates make
  // it the plain sphere, solved with the sphere's number of evaluations.
  const std::size_t n = 10;
  Problem problem;
  problem.id = "scaled-sphere-10";
  problem.variables = plain_variables(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double width = std::pow(10.0, -3.0 + double(i) * 9.0 / double(n - 1));
    problem.lower.push_back(-0.5 * width + 7.0 * width);
    problem.upper.push_back(0.5 * width + 7.0 * width);
  }
  problem.objective = [lower = problem.lower, upper = problem.upper](std::span<const double> x) {
    double f = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double u = (x[i] - 0.5 * (lower[i] + upper[i])) / (upper[i] - lower[i]) * 10.24;
      f += u * u;
    }
    return f;
  };
  const double m = median(evaluations_to_1e_8(problem, 20000, 11));
  EXPECT_GE(m, 1200.0);
  EXPECT_LE(m, 2200.0);
}

TEST(Cmaes, HandlesOneDimensionAndAVariableFixedByItsBounds) {
  // (x1 - 0.3)^2 on [-1, 1], and the same with a second variable whose bounds are equal.
  for (const std::size_t n : {1u, 2u}) {
    Problem problem;
    problem.id = "parabola-" + std::to_string(n);
    problem.variables = plain_variables(n);
    problem.lower.assign(n, -1.0);
    problem.upper.assign(n, 1.0);
    if (n == 2) problem.lower[1] = problem.upper[1] = 0.5;
    problem.objective = [](std::span<const double> x) { return (x[0] - 0.3) * (x[0] - 0.3); };
    const RunResult result = run(problem, {}, 5000, 1, 1e-12);
    EXPECT_EQ(result.termination, Termination::target_reached) << n << ": " << result.message;
    if (n == 2) {
      EXPECT_EQ(result.best_x[1], 0.5);
    }
  }
}

TEST(Cmaes, WithoutRestartsStopsByItselfNamingTheRule) {
  const RunResult result = run(make_problem("sphere-10"), {{"restarts", "none"}}, 100000, 2);
  EXPECT_EQ(result.termination, Termination::converged);
  EXPECT_LT(result.evaluations, 100000u);
  EXPECT_LT(result.best_f, 1e-10);
  EXPECT_NE(result.message.find("Tol"), std::string::npos) << result.message;
}

TEST(Cmaes, MaxRestartsEndsTheRunAfterThatManyRestarts) {
  const RunResult result =
      run(make_problem("sphere-4"), {{"restarts", "ipop"}, {"max_restarts", "2"}}, 1000000, 1);
  EXPECT_EQ(result.termination, Termination::converged);
  EXPECT_NE(result.message.find("after 2 restarts"), std::string::npos) << result.message;
}

// The first run's n x n matrices (six of them) and lambda x n samples pass 4 GiB between
// n = 9451 and 9452 (lambda = 4 + floor(3 ln n) = 31); at n = 100000 the run used to end in a
// bare std::bad_alloc after allocating for seconds.
TEST(Cmaes, PrecheckRefusesAWorkingSetAbove4GiB) {
  const auto solver = make_solver("cmaes");
  EXPECT_FALSE(solver->precheck(9451).has_value());
  const auto refusal = solver->precheck(9452);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("cmaes: the dimension is 9452 (lambda 31)"), std::string::npos)
      << *refusal;
  const RunResult result = run(make_problem("sphere-100000"), {}, 3, 1);
  EXPECT_EQ(result.termination, Termination::failed);
  EXPECT_EQ(result.evaluations, 0u);
  EXPECT_NE(result.message.find("above the limit of 4 GiB"), std::string::npos) << result.message;
}

TEST(Cmaes, RestartsGoOnUntilTheBudget) {
  for (const std::string restarts : {"ipop", "bipop"}) {
    const RunResult result = run(make_problem("sphere-4"), {{"restarts", restarts}}, 30000, 1);
    EXPECT_EQ(result.termination, Termination::budget_exhausted) << restarts;
    EXPECT_EQ(result.evaluations, 30000u);
  }
}

TEST(Cmaes, SolvesTheRotatedEllipsoidOfBbobInTenDimensionsInEverySeed) {
  // BBOB f10 (rotated ellipsoid, condition 1e6) in 10-D, instance 1: CMA-ES learns the
  // rotation; BBOB-2009's BIPOP-CMA-ES needed about 7e3 evaluations (aRT at 1e-8, its
  // published data), a quasi-Newton method's order. 2e4 leaves room for one restart.
  const Problem problem = make_problem("bbob-f10-10:instance=1");
  ASSERT_TRUE(problem.best_known.has_value());
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const RunResult result = run(problem, {}, 20000, seed, problem.best_known->value + 1e-8);
    EXPECT_EQ(result.termination, Termination::target_reached) << seed << ": " << result.message;
  }
}

TEST(Cmaes, SolvesTheLinearSlopeWithItsOptimumOnTheBoundQuickly) {
  // BBOB f5 (linear slope) in 10-D: the optimum is the corner x_opt = +-5 of the box, and f is
  // flat beyond it. Moving the mean onto the bound takes CMA-ES a few dozen generations; with
  // pycma's periodic transformation, which turns the corner into a smooth stationary point, it
  // took several thousand evaluations (3.7e3 in 20-D).
  const Problem problem = make_problem("bbob-f5-10:instance=1");
  ASSERT_TRUE(problem.best_known.has_value());
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const RunResult result = run(problem, {}, 1500, seed, problem.best_known->value + 1e-8);
    EXPECT_EQ(result.termination, Termination::target_reached) << seed << ": " << result.message;
    for (std::size_t j = 0; j < result.best_x.size(); ++j)
      EXPECT_EQ(std::abs(result.best_x[j]), 5.0) << seed << ", x_" << j;
  }
}

TEST(Cmaes, ShowingItsStateChangesNothingAndTheCovarianceIsPositiveDefinite) {
  const Problem problem = make_problem("bbob-f10-5:instance=2");
  const auto solver = make_solver("cmaes", {{"restarts", "ipop"}});
  RunOptions options;
  options.budget = 6000;
  options.seed = 7;
  const RunResult plain = solve(problem, *solver, options);
  std::vector<SolverState> states;
  options.state_sink = [&](const SolverState& state) { states.push_back(state); };
  const RunResult shown = solve(problem, *solver, options);
  testing::expect_identical_runs(plain, shown);
  ASSERT_GT(states.size(), 100u);
  const std::size_t n = problem.lower.size();
  std::uint64_t previous = 0;
  for (const SolverState& state : states) {
    EXPECT_EQ(state.kind, "gaussian");
    EXPECT_GE(state.evaluations, previous);
    previous = state.evaluations;
    ASSERT_EQ(state.mean.size(), n);
    ASSERT_EQ(state.covariance.size(), n * n);
    EXPECT_GT(state.sigma, 0.0);
    // Symmetric, and a Cholesky factorisation exists: positive definite.
    std::vector<double> l(n * n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j <= i; ++j) {
        EXPECT_EQ(state.covariance[i * n + j], state.covariance[j * n + i]);
        double sum = state.covariance[i * n + j];
        for (std::size_t k = 0; k < j; ++k)
          sum -= l[i * n + k] * l[j * n + k];
        if (i == j) {
          ASSERT_GT(sum, 0.0) << "at evaluation " << state.evaluations;
          l[i * n + i] = std::sqrt(sum);
        } else {
          l[i * n + j] = sum / l[j * n + j];
        }
      }
  }
  // The last generation may be cut short by the budget: no state follows it. After the last
  // state come at most a new run's start points and part of its first generation, each at most
  // twice the last generation's lambda (IPOP doubles it).
  EXPECT_LE(states.back().evaluations, shown.evaluations);
  const std::uint64_t last_lambda =
      states.back().evaluations - states[states.size() - 2].evaluations;
  EXPECT_LT(shown.evaluations - states.back().evaluations, 4 * last_lambda);
}

}  // namespace
}  // namespace gfo
