// NLopt's local methods (BOBYQA, Nelder-Mead, Subplex, COBYLA) with restarts, and MLSL-LDS:
// they reach the precision their authors report on the classic test functions within budgets
// of the order those reports give, restart when they converge, keep a constraint, and refuse
// what does not apply to them.
#include <gfo/solvers/nlopt_solver.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include <gfo/problems/registry.hpp>
#include <gfo/solvers/registry.hpp>

#include "tests/solvers/identical_runs.hpp"

namespace gfo {
namespace {

RunResult run(const std::string& solver, const std::string& problem, std::uint64_t budget,
              std::uint64_t seed, const ParameterMap& options = {},
              std::optional<double> target = std::nullopt) {
  RunOptions run_options;
  run_options.budget = budget;
  run_options.seed = seed;
  run_options.target = target;
  return solve(make_problem(problem), *make_solver(solver, options), run_options);
}

// Each trial starts at a uniform point of the registry's box and must reach f <= 1e-8 (the
// minimum is 0 for both functions) within `budget`, for seeds 1-3.
void expect_reaches_1e8(const std::string& solver, const std::string& problem,
                        std::uint64_t budget) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RunResult result = run(solver, problem, budget, seed, {}, 1e-8);
    EXPECT_EQ(result.termination, Termination::target_reached)
        << solver << " on " << problem << ", seed " << seed << ": best " << result.best_f
        << " after " << result.evaluations << " (" << result.message << ")";
  }
}

// Powell (2009), "The BOBYQA algorithm for bound constrained optimization without derivatives",
// DAMTP 2009/NA06: with 2n + 1 interpolation points a quadratic is identified from O(n) points
// beyond the first 2n + 1, and his test problems need evaluations of the order of tens of n;
// measured here: 24-35 evaluations on sphere-10, 1700-2600 on rosenbrock-10 (seeds 1-3).
TEST(NloptBobyqa, ReachesTheLiteraturePrecisionOnSphereAndRosenbrock) {
  expect_reaches_1e8("nlopt-bobyqa", "sphere-10", 200);
  expect_reaches_1e8("nlopt-bobyqa", "rosenbrock-2", 1000);
  expect_reaches_1e8("nlopt-bobyqa", "rosenbrock-10", 10000);
}

// Nelder and Mead (1965), "A simplex method for function minimization", Comput. J. 7:308-313:
// Rosenbrock's 2-D function from (-1.2, 1) is minimised in about two hundred evaluations; the
// simplex needs a few hundred n evaluations on a 10-D quadratic (measured: 930-1300).
TEST(NloptNelderMead, ReachesTheLiteraturePrecisionOnSphereAndRosenbrock) {
  expect_reaches_1e8("nlopt-neldermead", "sphere-10", 3000);
  expect_reaches_1e8("nlopt-neldermead", "rosenbrock-2", 1000);
  expect_reaches_1e8("nlopt-neldermead", "rosenbrock-10", 30000);
}

// Rowan (1990), "Functional stability analysis of numerical algorithms", PhD thesis, University
// of Texas at Austin: Subplex, Nelder-Mead on subspaces, beats the plain simplex on smooth
// problems as n grows (measured: 540-720 evaluations on sphere-10 against 930-1300). On
// rosenbrock-10 it stalls by the local minimum near (-1, 1, ..., 1), f = 3.99, without meeting
// its tolerances, so only the 2-D function is asked of it.
TEST(NloptSbplx, ReachesTheLiteraturePrecisionOnSphereAndRosenbrock) {
  expect_reaches_1e8("nlopt-sbplx", "sphere-10", 2000);
  expect_reaches_1e8("nlopt-sbplx", "rosenbrock-2", 1000);
}

// The tension/compression spring (Arora 1989; Coello 2000): best known weight 0.012665233 under
// four inequality constraints. COBYLA (Powell 1994) receives the constraints themselves; its
// best point must be feasible by the problem's own constraint function and within 1e-6 of the
// literature value.
TEST(NloptCobyla, KeepsTheConstraintsOfTheSpringAndReachesItsOptimum) {
  const Problem problem = make_problem("tension-compression-spring");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RunResult result = run("nlopt-cobyla", "tension-compression-spring", 20000, seed);
    ASSERT_NE(result.termination, Termination::failed) << result.message;
    ASSERT_FALSE(result.best_x.empty());
    EXPECT_LT(result.best_f, 0.012665233 + 1e-6) << "seed " << seed;
    EXPECT_GT(result.best_f, 0.012665233 - 1e-6) << "seed " << seed;
    std::vector<double> g(problem.num_constraints);
    problem.constraints(result.best_x, g);
    for (const double gi : g)
      EXPECT_LE(gi, 0.0);
  }
}

TEST(NloptLocal, RestartsWhenConvergedUntilTheBudgetAndStopsWithoutRestarts) {
  for (const char* id : {"nlopt-bobyqa", "nlopt-neldermead", "nlopt-sbplx", "nlopt-cobyla"}) {
    const RunResult restarted = run(id, "rastrigin-4", 20000, 2);
    EXPECT_EQ(restarted.termination, Termination::budget_exhausted) << id << restarted.message;
    EXPECT_EQ(restarted.evaluations, 20000u) << id;
    EXPECT_NE(restarted.message.find("restarts"), std::string::npos) << restarted.message;
    const RunResult once = run(id, "rastrigin-4", 20000, 2, {{"restarts", "false"}});
    EXPECT_EQ(once.termination, Termination::converged) << id << once.message;
    EXPECT_LT(once.evaluations, 20000u) << id;
    // Rastrigin-4 has about 10^4 local minima: restarts find better ones.
    EXPECT_LT(restarted.best_f, once.best_f) << id;
  }
}

// MLSL (Rinnooy Kan and Timmer 1987) is made for functions with a few basins: from its Sobol
// points it starts a local run only where no better point lies near, and finds the global
// minimum of Dixon and Szego's (1978) test functions: Hartmann H6 -3.32237, Shekel S10 -10.5364,
// six-hump camel -1.0316285. COBYLA's linear models, as MLSL's local method, stop short in the
// narrow wells of H6 and S10 (measured), so they are asked only of the camel.
TEST(NloptMlslLds, FindsTheGlobalMinimaOfDixonSzegoFunctionsWithEachLocalMethod) {
  const std::vector<std::pair<std::string, double>> all = {
      {"hartmann-6", -3.32236801}, {"shekel-10", -10.5364098}, {"six-hump-camel", -1.03162845}};
  for (const char* local : {"bobyqa", "neldermead", "sbplx", "cobyla"})
    for (const auto& [problem, minimum] : all) {
      if (std::string(local) == "cobyla" && problem != "six-hump-camel") continue;
      const RunResult result = run("nlopt-mlsl-lds", problem, 10000, 2, {{"local_method", local}});
      EXPECT_NE(result.termination, Termination::failed) << local << ": " << result.message;
      EXPECT_LT(result.best_f, minimum + 1e-6) << local << " on " << problem;
    }
}

TEST(NloptMlslLds, RefusesWhatIsNotItsOption) {
  EXPECT_THROW(make_solver("nlopt-mlsl-lds", {{"restarts", "false"}}), std::invalid_argument);
  EXPECT_THROW(make_solver("nlopt-bobyqa", {{"population", "10"}}), std::invalid_argument);
  EXPECT_THROW(make_solver("nlopt-bobyqa", {{"local_method", "sbplx"}}), std::invalid_argument);
}

// The working space the methods' own sources document, 8 bytes a double, against the 4 GiB cap:
// COBYLA's n(3n + 2m + 11) + 4m + 6 with m = 2n (NLopt makes each finite bound a constraint)
// passes it between n = 8756 and 8757; BOBYQA's (npt + 5)(npt + n) + 3n(n + 5)/2 with
// npt = 2n + 1 between 8458 and 8459; Nelder-Mead's (n + 1)^2 + 3n between 23167 and 23168.
// Past the cap COBYLA's int arithmetic on that size overflows and NLopt crashed the process.
TEST(NloptLocal, PrecheckRefusesWorkingSpaceAbove4GiB) {
  const std::vector<std::tuple<std::string, std::size_t>> largest = {
      {"nlopt-cobyla", 8756}, {"nlopt-bobyqa", 8458}, {"nlopt-neldermead", 23167}};
  for (const auto& [id, n] : largest) {
    const auto solver = make_solver(id);
    EXPECT_FALSE(solver->precheck(n).has_value()) << id << " at " << n;
    const auto refusal = solver->precheck(n + 1);
    ASSERT_TRUE(refusal.has_value()) << id << " at " << n + 1;
    EXPECT_NE(refusal->find(id + ": the dimension is " + std::to_string(n + 1)), std::string::npos)
        << *refusal;
    EXPECT_NE(refusal->find("above the limit of 4 GiB"), std::string::npos) << *refusal;
  }
  EXPECT_FALSE(make_solver("nlopt-sbplx")->precheck(100000).has_value());
  // MLSL holds its local method's working space.
  const auto mlsl = make_solver("nlopt-mlsl-lds", {{"local_method", "cobyla"}});
  EXPECT_FALSE(mlsl->precheck(8756).has_value());
  ASSERT_TRUE(mlsl->precheck(8757).has_value());
  EXPECT_NE(mlsl->precheck(8757)->find("local_method is cobyla"), std::string::npos);
}

// solve() (the CLI's, Python's and the studio's way to a trial) fails a refused trial before
// NLopt allocates anything: it used to crash inside COBYLA at n = 50000.
TEST(NloptLocal, ARefusedDimensionIsAFailedTrialWithoutEvaluations) {
  const RunResult result = run("nlopt-cobyla", "sphere-50000", 3, 1);
  EXPECT_EQ(result.termination, Termination::failed);
  EXPECT_EQ(result.evaluations, 0u);
  EXPECT_NE(result.message.find("above the limit of 4 GiB"), std::string::npos) << result.message;
}

TEST(NloptLocal, SameSeedSameRunAcrossRestarts) {
  for (const char* id :
       {"nlopt-bobyqa", "nlopt-neldermead", "nlopt-sbplx", "nlopt-cobyla", "nlopt-mlsl-lds"})
    testing::expect_identical_runs(run(id, "rastrigin-4", 5000, 7),
                                   run(id, "rastrigin-4", 5000, 7));
}

}  // namespace
}  // namespace gfo
