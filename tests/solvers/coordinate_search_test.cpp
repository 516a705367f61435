// The separability test and the coordinate sweep against the definitions of the functions:
// BBOB's f1-f5 are its separable group and f6-f24 are not (Hansen, Finck, Ros and Auger 2009,
// "Real-parameter black-box optimization benchmarking 2009: noiseless functions definitions");
// Rastrigin's and the sphere are sums of one term per coordinate, Rosenbrock's and Ackley's are
// not; each optimum is the literature's.
#include <gtest/gtest.h>

#include <string>

#include <gfo/problems/registry.hpp>
#include <gfo/solvers/coordinate_search.hpp>
#include <gfo/solvers/evaluator.hpp>

namespace gfo {
namespace {

std::vector<double> uniform_point(const Problem& problem, Rng& rng) {
  std::vector<double> x(problem.dimension());
  for (std::size_t j = 0; j < x.size(); ++j)
    x[j] = rng.uniform(problem.lower[j], problem.upper[j]);
  return x;
}

bool separable(const std::string& id, std::uint64_t seed) {
  const Problem problem = make_problem(id);
  Evaluator evaluator(problem, StopRules{});
  Rng rng(seed);
  const std::vector<double> base = uniform_point(problem, rng);
  const bool result = coordinate_search::additively_separable(evaluator, base, rng);
  EXPECT_EQ(evaluator.evaluations(), 2 * problem.dimension() + 1) << id;
  return result;
}

TEST(CoordinateSearch, TheTestPassesSeparableFunctionsAndFailsTheOthers) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    // 300-D: the 601 points in three batches.
    for (const std::string id : {"sphere-10", "rastrigin-10", "rastrigin-2", "sphere-300"})
      EXPECT_TRUE(separable(id, seed)) << id << ", seed " << seed;
    for (const std::string id : {"rosenbrock-10", "ackley-10", "rosenbrock-2", "rosenbrock-300"})
      EXPECT_FALSE(separable(id, seed)) << id << ", seed " << seed;
    for (int f = 1; f <= 24; ++f)
      for (const int d : {2, 10}) {
        const std::string id = "bbob-f" + std::to_string(f) + "-" + std::to_string(d) +
                               ":instance=" + std::to_string(seed);
        EXPECT_EQ(separable(id, seed), f <= 5) << id;
      }
  }
}

TEST(CoordinateSearch, AConstrainedProblemIsNotTestedAndCostsNothing) {
  // The tension/compression spring design (Arora 1989): four inequality constraints.
  const Problem problem = make_problem("tension-compression-spring");
  ASSERT_TRUE(problem.is_constrained());
  Evaluator evaluator(problem, StopRules{});
  Rng rng(1);
  EXPECT_FALSE(
      coordinate_search::additively_separable(evaluator, uniform_point(problem, rng), rng));
  EXPECT_EQ(evaluator.evaluations(), 0u);
}

TEST(CoordinateSearch, ReachesTheOptimumOfASeparableFunction) {
  // From a uniform point of the box, the search ends at the global minimum: Rastrigin's 0 at the
  // origin, BBOB's f_opt for the separable Rastrigin (f3), Bueche-Rastrigin (f4) and ellipsoid
  // (f2), within COCO's final target 1e-8, in at most 3 sweeps of n (101 + 6 * 40) evaluations.
  std::vector<std::string> ids = {"rastrigin-10", "rastrigin-2", "sphere-10"};
  for (const int f : {2, 3, 4})
    for (const int d : {2, 5, 10, 20})
      for (int instance = 1; instance <= 5; ++instance)
        ids.push_back("bbob-f" + std::to_string(f) + "-" + std::to_string(d) +
                      ":instance=" + std::to_string(instance));
  for (const std::string& id : ids) {
    const Problem problem = make_problem(id);
    ASSERT_TRUE(problem.best_known.has_value()) << id;
    StopRules rules;
    rules.budget = 1000000;
    Evaluator evaluator(problem, rules);
    Rng rng(7);
    std::vector<double> x = uniform_point(problem, rng);
    const double value = evaluator(x);
    coordinate_search::search(evaluator, x, value);
    EXPECT_LE(evaluator.best_f() - problem.best_known->value, 1e-8) << id;
    EXPECT_LE(problem.objective(x) - problem.best_known->value, 1e-8) << id;
    EXPECT_LE(evaluator.evaluations(), 1 + 3 * problem.dimension() * (101 + 6 * 40)) << id;
  }
}

}  // namespace
}  // namespace gfo
