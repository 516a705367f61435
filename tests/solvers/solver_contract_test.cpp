// The tests every registered solver passes, whatever its family: valid defaults, bad options
// refused by name, determinism under a seed (also in two threads at once), clean ends on tiny
// budgets, failures recorded rather than thrown, and the optimum of easy problems found.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include <gfo/problems/registry.hpp>
#include <gfo/solvers/registry.hpp>
#include "tests/solvers/identical_runs.hpp"

namespace gfo {
namespace {

class SolverContract : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> all_solver_ids() {
  std::vector<std::string> ids;
  for (const auto& info : solver_infos())
    ids.push_back(info.id);
  return ids;
}

RunResult run(const std::string& solver_id, const std::string& problem_id, std::uint64_t budget,
              std::uint64_t seed) {
  const Problem problem = make_problem(problem_id);
  const auto solver = make_solver(solver_id);
  RunOptions options;
  options.budget = budget;
  options.seed = seed;
  return solve(problem, *solver, options);
}

TEST_P(SolverContract, DefaultOptionsAreValidAndFullyResolved) {
  const auto solver = make_solver(GetParam());
  EXPECT_EQ(solver->id(), GetParam());
  for (const auto& doc : solver_option_docs(GetParam()))
    EXPECT_EQ(solver->options().count(doc.name), 1u) << doc.name;
}

TEST_P(SolverContract, EachBadOptionIsRefusedWithItsName) {
  for (const auto& doc : solver_option_docs(GetParam())) {
    try {
      make_solver(GetParam(), {{doc.name, "not-a-value"}});
      ADD_FAILURE() << GetParam() << " accepted " << doc.name << "=not-a-value";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(doc.name), std::string::npos) << error.what();
    }
  }
  try {
    make_solver(GetParam(), {{"no_such_option", "1"}});
    ADD_FAILURE() << "unknown option accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_option"), std::string::npos);
  }
}

TEST_P(SolverContract, SameSeedGivesTheSameRunAlsoInTwoThreadsAtOnce) {
  const RunResult first = run(GetParam(), "rastrigin-4", 3000, 42);
  const RunResult second = run(GetParam(), "rastrigin-4", 3000, 42);
  testing::expect_identical_runs(first, second);
  RunResult in_thread_a, in_thread_b;
  std::thread a([&] { in_thread_a = run(GetParam(), "rastrigin-4", 3000, 42); });
  std::thread b([&] { in_thread_b = run(GetParam(), "rastrigin-4", 3000, 42); });
  a.join();
  b.join();
  testing::expect_identical_runs(first, in_thread_a);
  testing::expect_identical_runs(first, in_thread_b);
}

TEST_P(SolverContract, TinyBudgetsEndCleanly) {
  for (const std::uint64_t budget : {1u, 10u}) {
    const RunResult result = run(GetParam(), "branin", budget, 3);
    EXPECT_LE(result.evaluations, budget);
    EXPECT_NE(result.termination, Termination::failed) << result.message;
    EXPECT_TRUE(std::isfinite(result.best_f));
  }
}

TEST_P(SolverContract, SpendsExactlyTheBudgetAndNoMore) {
  // 777 is no multiple of any population: a run that would overshoot stops at the budget.
  const RunResult result = run(GetParam(), "rastrigin-4", 777, 8);
  EXPECT_LE(result.evaluations, 777u);
  if (result.termination != Termination::converged) {
    EXPECT_EQ(result.termination, Termination::budget_exhausted) << result.message;
    EXPECT_EQ(result.evaluations, 777u);
  }
  ASSERT_FALSE(result.trace.empty());
  EXPECT_LE(result.trace.back().evaluation, result.evaluations);
}

TEST_P(SolverContract, KeepsEveryPointInAnUnevenBox) {
  // Sides of very different widths, none centred on 0; the Evaluator refuses (as a failure) a
  // point outside, and every recorded point is checked here as well.
  Problem problem;
  problem.id = "uneven-box";
  problem.variables = plain_variables(3);
  problem.lower = {-1.0, 2.0, 10.0};
  problem.upper = {3.0, 2.5, 1000.0};
  problem.objective = [](std::span<const double> x) {
    return (x[0] - 2.9) * (x[0] - 2.9) + (x[1] - 2.0) * (x[1] - 2.0) + (x[2] - 500.0) * 1e-3;
  };
  const auto solver = make_solver(GetParam());
  RunOptions options;
  options.budget = 3000;
  options.seed = 4;
  options.record_points = 3000;
  const RunResult result = solve(problem, *solver, options);
  EXPECT_NE(result.termination, Termination::failed) << result.message;
  for (const auto& x : result.sampled_points)
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_GE(x[i], problem.lower[i]);
      EXPECT_LE(x[i], problem.upper[i]);
    }
}

TEST_P(SolverContract, RunsOnAConstrainedProblemAndReportsAFeasibleBest) {
  // The tension/compression spring (four constraints): whether a solver takes the constraints
  // or sees the Evaluator's penalty, the best it reports is feasible.
  const Problem problem = make_problem("tension-compression-spring");
  const RunResult result = run(GetParam(), "tension-compression-spring", 5000, 6);
  EXPECT_NE(result.termination, Termination::failed) << result.message;
  if (!result.best_x.empty()) {
    std::vector<double> g(problem.num_constraints);
    problem.constraints(result.best_x, g);
    for (const double gi : g)
      EXPECT_LE(gi, 0.0);
  }
}

TEST_P(SolverContract, FindsTheOptimumOfEasyProblems) {
  // Literature minima: sphere 0; Branin 0.397887 (Dixon and Szego 1978).
  for (const auto& [problem, optimum] :
       {std::pair{"sphere-2", 0.0}, {"branin", 0.397887357729739}}) {
    const RunResult result = run(GetParam(), problem, 5000, 5);
    EXPECT_NE(result.termination, Termination::failed) << result.message;
    EXPECT_LT(result.best_f - optimum, 0.05) << GetParam() << " on " << problem;
  }
}

TEST_P(SolverContract, AThrowingObjectiveEndsTheTrialAsFailedWithItsMessage) {
  Problem problem = make_problem("sphere-2");
  auto calls = std::make_shared<int>(0);
  problem.objective_batch = nullptr;
  problem.objective = [calls](std::span<const double>) -> double {
    if (++*calls > 20) throw std::runtime_error("objective broke at call 21");
    return 1.0;
  };
  const auto solver = make_solver(GetParam());
  RunOptions options;
  options.budget = 1000;
  const RunResult result = solve(problem, *solver, options);
  EXPECT_EQ(result.termination, Termination::failed);
  EXPECT_EQ(result.message, "objective broke at call 21");
  EXPECT_EQ(result.best_f, 1.0);
}

TEST_P(SolverContract, TargetEndsTheRunEarly) {
  const Problem problem = make_problem("sphere-2");
  const auto solver = make_solver(GetParam());
  RunOptions options;
  options.budget = 100000;
  options.target = 1.0;  // a tenth of the box's half-width squared: easy to reach
  const RunResult result = solve(problem, *solver, options);
  EXPECT_EQ(result.termination, Termination::target_reached) << result.message;
  EXPECT_LE(result.best_f, 1.0);
  EXPECT_LT(result.evaluations, 100000u);
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, SolverContract, ::testing::ValuesIn(all_solver_ids()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace gfo
