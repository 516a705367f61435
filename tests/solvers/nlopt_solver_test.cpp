// The NLopt adapters: each of the five methods finds known optima, ends cleanly on tiny budgets,
// is reproducible from its seed (also in two threads at once), carries the objective's failure
// and the target across optimize(), and refuses bad options by name; ISRES keeps constraints.
#include <gfo/solvers/nlopt_solver.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include <gfo/problems/registry.hpp>
#include <gfo/solvers/registry.hpp>

#include "tests/solvers/identical_runs.hpp"

namespace gfo {
namespace {

// Branin-Hoo, as in Dixon and Szego (1978); minimum 0.397887357729739 at three points.
constexpr double kBraninMinimum = 0.397887357729739;

Problem local_branin() {
  Problem p;
  p.id = "branin";
  p.variables = plain_variables(2);
  p.lower = {-5.0, 0.0};
  p.upper = {10.0, 15.0};
  p.objective = [](std::span<const double> x) {
    constexpr double pi = std::numbers::pi;
    const double b = 5.1 / (4.0 * pi * pi), c = 5.0 / pi, t = 1.0 / (8.0 * pi);
    const double u = x[1] - b * x[0] * x[0] + c * x[0] - 6.0;
    return u * u + 10.0 * (1.0 - t) * std::cos(x[0]) + 10.0;
  };
  return p;
}

Problem local_sphere(std::size_t n) {
  Problem p;
  p.id = "sphere-" + std::to_string(n);
  p.variables = plain_variables(n);
  p.lower.assign(n, -5.12);
  p.upper.assign(n, 5.12);
  p.objective = [](std::span<const double> x) {
    double sum = 0.0;
    for (const double xi : x)
      sum += xi * xi;
    return sum;
  };
  return p;
}

// The registry's problem once it is there, the local definition until then.
Problem easy_problem(const std::string& id) {
  try {
    return make_problem(id);
  } catch (const std::invalid_argument&) {
    return id == "branin" ? local_branin() : local_sphere(2);
  }
}

RunResult run(const std::string& solver_id, const Problem& problem, RunOptions options,
              const ParameterMap& solver_options = {}) {
  const auto solver = make_solver(solver_id, solver_options);
  return solve(problem, *solver, options);
}

class NloptSolverTest : public ::testing::TestWithParam<std::string> {
 protected:
  bool stochastic() const { return GetParam().find("direct") == std::string::npos; }
};

TEST_P(NloptSolverTest, IsRegisteredWithValidDefaults) {
  const auto solver = make_solver(GetParam());
  EXPECT_EQ(solver->id(), GetParam());
  EXPECT_EQ(solver->options().at("xtol_rel"), "0");
  EXPECT_EQ(solver->options().at("ftol_rel"), "0");
}

TEST_P(NloptSolverTest, FindsBraninMinimum) {
  RunOptions options;
  options.budget = 5000;
  options.seed = 7;
  const RunResult result = run(GetParam(), easy_problem("branin"), options);
  ASSERT_NE(result.termination, Termination::failed) << result.message;
  EXPECT_NEAR(result.best_f, kBraninMinimum, 1e-3) << brief_report(result);
  EXPECT_LE(result.evaluations, options.budget);
}

TEST_P(NloptSolverTest, FindsSphereMinimum) {
  RunOptions options;
  options.budget = 5000;
  options.seed = 11;
  const RunResult result = run(GetParam(), easy_problem("sphere-2"), options);
  ASSERT_NE(result.termination, Termination::failed) << result.message;
  EXPECT_LT(result.best_f, 1e-3) << brief_report(result);
}

TEST_P(NloptSolverTest, TinyBudgetsEndCleanly) {
  for (const std::uint64_t budget : {1ULL, 10ULL}) {
    RunOptions options;
    options.budget = budget;
    const RunResult result = run(GetParam(), easy_problem("branin"), options);
    EXPECT_EQ(result.termination, Termination::budget_exhausted)
        << "budget " << budget << ": " << result.message;
    EXPECT_LE(result.evaluations, budget);
    EXPECT_GE(result.evaluations, 1u);
    EXPECT_FALSE(result.best_x.empty());
  }
}

TEST_P(NloptSolverTest, NloptIsChargedExactlyTheBudget) {
  // maxeval is the budget: NLopt stops itself exactly when the Evaluator's count reaches it.
  RunOptions options;
  options.budget = 777;
  const RunResult result = run(GetParam(), easy_problem("branin"), options);
  EXPECT_EQ(result.termination, Termination::budget_exhausted) << result.message;
  EXPECT_EQ(result.evaluations, 777u);
}

TEST_P(NloptSolverTest, SameSeedGivesSameTrace) {
  const Problem problem = easy_problem("branin");
  RunOptions options;
  options.budget = 2000;
  options.seed = 42;
  const RunResult first = run(GetParam(), problem, options);
  const RunResult second = run(GetParam(), problem, options);
  testing::expect_identical_runs(first, second);
  if (stochastic()) {  // the seed must matter, or the identity above proves nothing
    options.seed = 43;
    const RunResult other = run(GetParam(), problem, options);
    EXPECT_NE(first.best_x, other.best_x);
  }
}

TEST_P(NloptSolverTest, SameSeedGivesSameTraceInTwoThreadsAtOnce) {
  const Problem problem = easy_problem("branin");
  RunOptions options;
  options.budget = 50000;
  options.seed = 5;
  const auto solver = make_solver(GetParam());
  const RunResult alone = solve(problem, *solver, options);
  RunResult in_thread[2];
  std::atomic<int> ready{0};
  auto work = [&](int i) {
    ++ready;
    while (ready.load() < 2) {
    }  // start together so the two optimize() calls overlap
    in_thread[i] = solve(problem, *solver, options);
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  testing::expect_identical_runs(alone, in_thread[0]);
  testing::expect_identical_runs(alone, in_thread[1]);
}

TEST_P(NloptSolverTest, ThrowingObjectiveFailsWithItsMessage) {
  Problem problem = local_branin();
  auto calls = std::make_shared<int>(0);
  problem.objective = [calls](std::span<const double>) -> double {
    if (++*calls == 5) throw std::runtime_error("model diverged at call 5");
    return 1.0;
  };
  RunOptions options;
  options.budget = 1000;
  const RunResult result = run(GetParam(), problem, options);
  EXPECT_EQ(result.termination, Termination::failed);
  EXPECT_EQ(result.message, "model diverged at call 5");
  EXPECT_EQ(result.evaluations, 5u);
  EXPECT_EQ(*calls, 5);  // nothing evaluated once the run was stopping
}

TEST_P(NloptSolverTest, TargetStopsTheRun) {
  RunOptions options;
  options.budget = 100000;
  options.target = 0.41;
  const RunResult result = run(GetParam(), easy_problem("branin"), options);
  EXPECT_EQ(result.termination, Termination::target_reached) << result.message;
  EXPECT_LE(result.best_f, 0.41);
  EXPECT_GE(result.best_f, kBraninMinimum - 1e-12);
  EXPECT_LT(result.evaluations, options.budget);
}

TEST_P(NloptSolverTest, TimeLimitStopsTheRun) {
  RunOptions options;
  options.budget = 1000000000;
  options.max_wall_seconds = 0.02;
  const RunResult result = run(GetParam(), easy_problem("sphere-2"), options);
  EXPECT_EQ(result.termination, Termination::time_limit) << result.message;
  EXPECT_LT(result.evaluations, options.budget);
}

TEST_P(NloptSolverTest, ToleranceLetsNloptStopByItself) {
  // NLopt's ESCH checks no tolerance (only maxeval, maxtime, stopval): nothing to stop it.
  if (GetParam() == "nlopt-esch") GTEST_SKIP() << "GN_ESCH ignores xtol_rel and ftol_rel";
  RunOptions options;
  options.budget = 200000;
  const RunResult result = run(GetParam(), easy_problem("branin"), options,
                               {{"ftol_rel", "1e-6"}, {"xtol_rel", "1e-6"}});
  EXPECT_EQ(result.termination, Termination::converged) << brief_report(result);
  EXPECT_EQ(result.message.rfind("NLopt: ", 0), 0u) << result.message;
  EXPECT_LT(result.evaluations, options.budget);
  EXPECT_NEAR(result.best_f, kBraninMinimum, 1e-3);
}

TEST_P(NloptSolverTest, BadOptionsAreRefusedByName) {
  for (const auto& [name, value] : std::vector<std::pair<std::string, std::string>>{
           {"xtol_rel", "-1"}, {"ftol_rel", "-0.5"}, {"xtol_rel", "abc"}}) {
    try {
      make_solver(GetParam(), {{name, value}});
      ADD_FAILURE() << name << "=" << value << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
    }
  }
  const std::string population_value = stochastic() ? "-3" : "10";
  try {
    make_solver(GetParam(), {{"population", population_value}});
    ADD_FAILURE() << "population=" << population_value << " was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("population"), std::string::npos) << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, NloptSolverTest,
                         ::testing::Values("nlopt-crs2", "nlopt-isres", "nlopt-direct",
                                           "nlopt-direct-l", "nlopt-esch"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(NloptOptions, ValidateNamesFieldAndValue) {
  NloptCrs2::Options options;
  options.xtol_rel = -2.0;
  try {
    NloptSolverFor<NloptCrs2> solver(options);
    ADD_FAILURE() << "xtol_rel = -2 was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("xtol_rel"), std::string::npos) << what;
    EXPECT_NE(what.find("-2"), std::string::npos) << what;
  }
  NloptIsres::Options bad_population;
  bad_population.population = -1;
  EXPECT_THROW(NloptSolverFor<NloptIsres>{bad_population}, std::invalid_argument);
}

TEST(NloptCrs2, PopulationTooSmallForTheDimensionFailsClearly) {
  // CRS2 needs at least n + 1 points (NLopt's crs.c returns INVALID_ARGS for less); the
  // precheck that solve() asks first fails the run with that rule, before NLopt is called.
  RunOptions options;
  options.budget = 100;
  const RunResult result = run("nlopt-crs2", local_sphere(5), options, {{"population", "3"}});
  EXPECT_EQ(result.termination, Termination::failed);
  EXPECT_EQ(result.evaluations, 0u);
  EXPECT_NE(result.message.find("nlopt-crs2: population is 3"), std::string::npos)
      << result.message;
  EXPECT_NE(result.message.find("needs at least dimension + 1 = 6"), std::string::npos)
      << result.message;
}

// min (x1 - 2)^2 + (x2 - 1)^2 subject to x1 + x2 <= 2 and x1 - x2 <= 1 on [-3, 3]^2: the free
// minimum (2, 1) violates both; the first alone gives (1.5, 0.5), which meets x1 - x2 = 1, the
// second, with equality. The KKT point is the vertex (1.5, 0.5), f = 0.5.
Problem constrained_quadratic(std::shared_ptr<int> objective_calls,
                              std::shared_ptr<int> constraint_calls) {
  Problem p;
  p.id = "constrained-quadratic";
  p.variables = plain_variables(2);
  p.lower = {-3.0, -3.0};
  p.upper = {3.0, 3.0};
  p.objective = [objective_calls](std::span<const double> x) {
    ++*objective_calls;
    return (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
  };
  p.num_constraints = 2;
  p.constraints = [constraint_calls](std::span<const double> x, std::span<double> g) {
    ++*constraint_calls;
    g[0] = x[0] + x[1] - 2.0;
    g[1] = x[0] - x[1] - 1.0;
  };
  return p;
}

TEST(NloptIsres, RespectsConstraintsAndChargesEachPointOnce) {
  auto objective_calls = std::make_shared<int>(0);
  auto constraint_calls = std::make_shared<int>(0);
  const Problem problem = constrained_quadratic(objective_calls, constraint_calls);
  RunOptions options;
  options.budget = 20000;
  options.seed = 3;
  const RunResult result = run("nlopt-isres", problem, options);
  ASSERT_EQ(result.termination, Termination::budget_exhausted) << result.message;
  ASSERT_EQ(result.best_x.size(), 2u);
  EXPECT_LE(result.best_x[0] + result.best_x[1], 2.0);
  EXPECT_LE(result.best_x[0] - result.best_x[1], 1.0);
  EXPECT_NEAR(result.best_f, 0.5, 1e-3);
  EXPECT_NEAR(result.best_x[0], 1.5, 0.05);
  EXPECT_NEAR(result.best_x[1], 0.5, 0.05);
  EXPECT_EQ(result.evaluations, 20000u);
  EXPECT_EQ(*objective_calls, 20000);
  EXPECT_EQ(*constraint_calls, 20000);
}

}  // namespace
}  // namespace gfo
