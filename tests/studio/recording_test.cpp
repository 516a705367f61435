// solve_recorded: the steps hold exactly the points the Evaluator itself records (its
// record_points), in order, grouped by the solver's batches or by the fixed count.
#include <gfo/studio/recording.hpp>

#include <gtest/gtest.h>

#include <gfo/problems/registry.hpp>
#include <gfo/solvers/registry.hpp>

namespace gfo::studio {
namespace {

std::vector<std::vector<double>> flatten(const RecordedRun& run) {
  std::vector<std::vector<double>> points;
  for (const auto& step : run.steps)
    points.insert(points.end(), step.x.begin(), step.x.end());
  return points;
}

RunOptions options(std::uint64_t budget, std::uint64_t seed) {
  RunOptions o;
  o.budget = budget;
  o.seed = seed;
  o.record_points = budget;  // the Evaluator's own record, to compare with
  return o;
}

TEST(SolveRecorded, GaGenerationsAreSteps) {
  const Problem problem = make_problem("branin");
  const auto solver = make_solver("ga", {{"population", "20"}, {"elites", "4"}});
  const RecordedRun run = solve_recorded(problem, *solver, options(500, 3), 10);
  ASSERT_GT(run.steps.size(), 3u);
  // The first generation is drawn whole; each later one breeds population - elites designs,
  // or (a restart) draws a whole population again.
  EXPECT_EQ(run.steps[0].x.size(), 20u);
  for (std::size_t k = 1; k + 1 < run.steps.size(); ++k) {
    EXPECT_TRUE(run.steps[k].batch);
    const std::size_t size = run.steps[k].x.size();
    EXPECT_TRUE(size == 16u || size == 20u) << "generation " << k + 1 << ": " << size;
  }
  EXPECT_EQ(flatten(run), run.result.sampled_points);
  EXPECT_EQ(run.result.evaluations, 500u);
  std::size_t next = 1;
  for (const auto& step : run.steps) {
    EXPECT_EQ(step.first_evaluation, next);
    next += step.x.size();
  }
}

TEST(SolveRecorded, SinglePointsAreGroupedByTheFixedCount) {
  const Problem problem = make_problem("six-hump-camel");
  const auto solver = make_solver("nlopt-direct");
  const RecordedRun run = solve_recorded(problem, *solver, options(95, 1), 10);
  ASSERT_EQ(run.steps.size(), 10u);  // 9 groups of 10 and one of 5
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_FALSE(run.steps[k].batch);
    EXPECT_EQ(run.steps[k].x.size(), 10u);
  }
  EXPECT_EQ(run.steps[9].x.size(), 5u);
  EXPECT_EQ(flatten(run), run.result.sampled_points);
  // The values are the problem's own.
  for (const auto& step : run.steps)
    for (std::size_t i = 0; i < step.x.size(); ++i)
      EXPECT_EQ(step.f[i], problem.objective(step.x[i]));
}

TEST(SolveRecorded, TheRunIsGfoSolvesRun) {
  const Problem problem = make_problem("rastrigin-2");
  const auto solver = make_solver("cmaes");
  const RecordedRun run = solve_recorded(problem, *solver, options(300, 5), 7);
  const RunResult plain = solve(problem, *solver, options(300, 5));
  EXPECT_EQ(run.result.best_f, plain.best_f);
  EXPECT_EQ(run.result.best_x, plain.best_x);
  EXPECT_EQ(run.result.sampled_points, plain.sampled_points);
  EXPECT_THROW(solve_recorded(problem, *solver, options(10, 1), 0), std::invalid_argument);
}

}  // namespace
}  // namespace gfo::studio
