// pagmo2's algorithms behind gfo::Solver: the adapter's boundary stays free of pagmo and Eigen,
// each of the nine runs in this program (compiled with gfobench's flags, -march=native
// included) and reaches the figures published for it, restarts and seeds behave as documented,
// and pagmo's refusals are found before a run.
#include <gfo/solvers/pagmo_solver.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <gfo/problems/registry.hpp>
#include <gfo/solvers/registry.hpp>

#include "solvers/pagmo/adapter.hpp"
#include "tests/solvers/identical_runs.hpp"

// The boundary: were pagmo's headers or Eigen reachable from the adapter's header, this program
// (compiled with -march=native) would lay out pagmo's Eigen members unlike libpagmo.
#if defined(EIGEN_WORLD_VERSION) || defined(PAGMO_VERSION_STRING) || defined(PAGMO_VERSION_MAJOR)
#error "solvers/pagmo/adapter.hpp must not include pagmo or Eigen"
#endif

namespace gfo {
namespace {

RunResult run(const std::string& solver, const std::string& problem, std::uint64_t budget,
              std::uint64_t seed, const ParameterMap& options = {}) {
  RunOptions run_options;
  run_options.budget = budget;
  run_options.seed = seed;
  return solve(make_problem(problem), *make_solver(solver, options), run_options);
}

double median_best(const std::string& solver, const std::string& problem, std::uint64_t budget,
                   int seeds, const ParameterMap& options = {}) {
  std::vector<double> best;
  for (int seed = 1; seed <= seeds; ++seed)
    best.push_back(run(solver, problem, budget, static_cast<std::uint64_t>(seed), options).best_f);
  std::sort(best.begin(), best.end());
  return best[best.size() / 2];
}

std::vector<std::string> pagmo_ids() {
  std::vector<std::string> ids;
  for (const auto& info : solver_infos())
    if (info.family == PagmoFamily::name) ids.push_back(info.id);
  return ids;
}

class PagmoEachSolver : public ::testing::TestWithParam<std::string> {};

// Each of the nine, run through the adapter from this -march=native program: a broken layout
// crashes or returns garbage here. Sphere-10 from a uniform start at 20000 evaluations: every
// method gets below 1 (a point within 0.32 of the optimum on the box [-5.12, 5.12]^10, where
// a uniform point has f ~ 87), and it spends the whole budget or ends by itself.
TEST_P(PagmoEachSolver, RunsThroughTheAdapterAndImprovesOnSphere) {
  const RunResult result = run(GetParam(), "sphere-10", 20000, 3);
  EXPECT_NE(result.termination, Termination::failed) << result.message;
  EXPECT_EQ(result.evaluations, 20000u) << result.message;
  EXPECT_LT(result.best_f, 1.0) << GetParam();
  ASSERT_EQ(result.best_x.size(), 10u);
}

TEST_P(PagmoEachSolver, WithoutRestartsReturnsWhenTheRunEnds) {
  const RunResult result = run(GetParam(), "sphere-2", 100000, 2, {{"restarts", "false"}});
  EXPECT_NE(result.termination, Termination::failed) << result.message;
  if (result.termination == Termination::converged) {
    EXPECT_NE(result.message.find("restarts off"), std::string::npos) << result.message;
    EXPECT_LT(result.evaluations, 100000u);
  }
}

TEST_P(PagmoEachSolver, DifferentSeedsGiveDifferentRuns) {
  const RunResult a = run(GetParam(), "rastrigin-4", 2000, 1);
  const RunResult b = run(GetParam(), "rastrigin-4", 2000, 2);
  EXPECT_NE(a.best_x, b.best_x);
}

INSTANTIATE_TEST_SUITE_P(Pagmo, PagmoEachSolver, ::testing::ValuesIn(pagmo_ids()),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Figures from outside gfobench, measured with pagmo 2.18 directly (100000 evaluations, 11
// seeds, medians): DE1220 rastrigin-10 1.5e-14 and ackley-10 1.2e-13; SaDE rastrigin-10 3.8e-14;
// CMA-ES one run (sigma0 0.3 of the box, lambda 4 + 3 ln n) rastrigin-10 12.9, rosenbrock-10
// 2.9e-13; CMA-ES with IPOP restarts rastrigin-10 3.8e-14. Checked here on 5 seeds, with
// margins for the smaller sample.
TEST(PagmoFigures, De1220AndSadeSolveRastrigin10) {
  EXPECT_LT(median_best("pagmo-de1220", "rastrigin-10", 100000, 5), 1e-12);
  EXPECT_LT(median_best("pagmo-sade", "rastrigin-10", 100000, 5), 1e-12);
  EXPECT_LT(median_best("pagmo-de1220", "ackley-10", 100000, 5), 1e-11);
}

TEST(PagmoFigures, CmaesOneRunIsTrappedOnRastriginAndIpopIsNot) {
  const double one_run =
      median_best("pagmo-cmaes", "rastrigin-10", 100000, 5, {{"restarts", "false"}});
  EXPECT_GT(one_run, 3.0);  // a local minimum: each one off the optimum adds about 1
  EXPECT_LT(one_run, 40.0);
  EXPECT_LT(median_best("pagmo-cmaes", "rastrigin-10", 100000, 5, {{"population_increase", "2"}}),
            1e-12);
  EXPECT_LT(median_best("pagmo-cmaes", "rosenbrock-10", 100000, 5, {{"restarts", "false"}}), 1e-10);
}

TEST(PagmoRuns, SameSeedSameRunWithRestartsAndGrowingPopulation) {
  const ParameterMap ipop = {{"population_increase", "2"}};
  testing::expect_identical_runs(run("pagmo-cmaes", "rastrigin-10", 30000, 9, ipop),
                                 run("pagmo-cmaes", "rastrigin-10", 30000, 9, ipop));
}

TEST(PagmoRuns, ThePopulationGrowsAtEachRestart) {
  // Runs end by pagmo's own rule, so with the same seed a growing population gives another run.
  const RunResult plain = run("pagmo-cmaes", "rastrigin-4", 20000, 5);
  const RunResult growing =
      run("pagmo-cmaes", "rastrigin-4", 20000, 5, {{"population_increase", "2"}});
  const bool same = plain.trace.size() == growing.trace.size() &&
                    std::equal(plain.trace.begin(), plain.trace.end(), growing.trace.begin(),
                               [](const TracePoint& a, const TracePoint& b) {
                                 return a.evaluation == b.evaluation && a.best_f == b.best_f;
                               });
  EXPECT_FALSE(same);
}

TEST(PagmoPrecheck, RefusesPopulationsPagmoRejects) {
  const auto de = make_solver("pagmo-de1220", {{"population", "5"}});
  const auto refusal = de->precheck(10);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("at least 7"), std::string::npos) << *refusal;
  EXPECT_FALSE(make_solver("pagmo-de1220")->precheck(10).has_value());
  EXPECT_THROW(make_solver("pagmo-gaco", {{"population", "10"}}), std::invalid_argument);
}

// pagmo's lbest ring (src/algorithms/pso.cpp, initialize_topology__lbest) takes neighb_param / 2
// particles on each side, indexed modulo the swarm by one wrap: no neighbour, or a ring wider
// than the swarm, reads out of bounds inside pagmo. Both are refused before a run; the
// narrowest ring on the smallest swarm that pagmo indexes in bounds runs.
TEST(PagmoPrecheck, RefusesPsoRingsPagmoWouldIndexOutOfBounds) {
  try {
    make_solver("pagmo-pso", {{"neighb_param", "1"}});
    ADD_FAILURE() << "neighb_param 1 with the lbest ring was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("neighb_param"), std::string::npos) << error.what();
  }
  EXPECT_NO_THROW(make_solver("pagmo-pso", {{"neighb_param", "1"}, {"neighb_type", "1"}}));
  const auto one = make_solver("pagmo-pso", {{"population", "1"}});
  const auto refusal = one->precheck(10);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("neighb_param / 2 at most the population"), std::string::npos)
      << *refusal;
  EXPECT_TRUE(make_solver("pagmo-pso", {{"population", "3"}, {"neighb_param", "8"}})
                  ->precheck(10)
                  .has_value());
  const RunResult two = run("pagmo-pso", "rastrigin-10", 600, 1, {{"population", "2"}});
  EXPECT_EQ(two.evaluations, 600u);
}

TEST(PagmoAdapter, RethrowsWhatTheObjectiveThrowsAndRefusesBadSettings) {
  pagmo_adapter::Problem problem;
  problem.lower = {-1.0, -1.0};
  problem.upper = {1.0, 1.0};
  int calls = 0;
  problem.objective = [&](const std::vector<double>&) -> double {
    if (++calls == 50) throw std::domain_error("fiftieth");
    return 1.0;
  };
  problem.remaining = [] { return std::uint64_t{1000}; };
  pagmo_adapter::Settings settings;
  settings.algorithm = pagmo_adapter::Algorithm::sade;
  settings.population = 10;
  settings.allowed_variants = {2};
  EXPECT_THROW(pagmo_adapter::minimize(settings, problem, 1), std::domain_error);
  EXPECT_EQ(calls, 50);     // nothing evaluated after the throw
  settings.population = 3;  // SaDE needs 7
  calls = 0;
  EXPECT_THROW(pagmo_adapter::minimize(settings, problem, 1), pagmo_adapter::Refusal);
}

}  // namespace
}  // namespace gfo
