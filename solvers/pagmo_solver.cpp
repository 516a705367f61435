#include <gfo/solvers/pagmo_solver.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/pagmo/adapter.hpp"

namespace gfo {

namespace {

using pagmo_adapter::Algorithm;

// The population used at dimension n when none is given: CMA-ES and xNES 4 + floor(3 ln n) (at
// least 5, pagmo's minimum), GACO ker, simulated annealing 1, the others 20.
std::size_t default_population(const pagmo_adapter::Settings& settings, std::size_t n) {
  switch (settings.algorithm) {
    case Algorithm::cmaes:
    case Algorithm::xnes:
      return std::max<std::size_t>(
          5, 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(static_cast<double>(n)))));
    case Algorithm::gaco:
      return settings.ker;
    case Algorithm::simulated_annealing:
      return 1;
    default:
      return 20;
  }
}

// The smallest population pagmo 2.18 accepts for each method.
std::size_t minimum_population(const pagmo_adapter::Settings& settings) {
  switch (settings.algorithm) {
    case Algorithm::cmaes:
    case Algorithm::xnes:
      return 5;
    case Algorithm::sade:
    case Algorithm::de1220:
      return 7;
    case Algorithm::gaco:
      return settings.ker;
    case Algorithm::bee_colony:
    case Algorithm::sga:
      return 2;
    default:
      return 1;
  }
}

// The settings of `plan` at dimension n, the population resolved.
pagmo_adapter::Settings settings_at(const PagmoSolver::Plan& plan, std::size_t n) {
  pagmo_adapter::Settings settings;
  plan(settings);
  if (settings.population == 0)
    settings.population = static_cast<unsigned>(default_population(settings, n));
  settings.max_population = static_cast<unsigned>(kPagmoMaxPopulation);
  return settings;
}

}  // namespace

std::optional<std::string> PagmoSolver::precheck(std::size_t dimension) const {
  const pagmo_adapter::Settings settings = settings_at(plan_, dimension);
  const std::size_t population = settings.population;
  const std::size_t least = minimum_population(settings);
  if (population < least)
    return id() + ": population is " + std::to_string(population) + "; pagmo's " + id().substr(6) +
           " needs at least " + std::to_string(least);
  // pagmo's lbest ring indexes neighb_param / 2 particles on each side modulo the swarm without
  // wrapping more than once: a wider ring than the swarm reads out of bounds (a crash).
  if (settings.algorithm == Algorithm::pso && settings.neighb_type == 2 &&
      settings.neighb_param / 2 > population)
    return id() + ": population is " + std::to_string(population) + " and neighb_param " +
           std::to_string(settings.neighb_param) +
           "; pagmo's lbest ring (neighb_type 2) needs neighb_param / 2 at most the population";
  // Points and values, twice (pagmo copies the population into each evolve), and CMA-ES's
  // and xNES's n x n matrices.
  const double n = static_cast<double>(dimension);
  double bytes = 2.0 * static_cast<double>(population) * (n + 2.0) * 8.0;
  if (settings.algorithm == Algorithm::cmaes || settings.algorithm == Algorithm::xnes)
    bytes += 6.0 * n * n * 8.0;
  return memory_precheck(id(), "population", std::to_string(population), bytes);
}

std::string PagmoSolver::minimize(Evaluator& evaluator, std::uint64_t seed) const {
  const std::size_t n = evaluator.dimension();
  const pagmo_adapter::Settings settings = settings_at(plan_, n);
  pagmo_adapter::Problem problem;
  problem.lower.assign(evaluator.lower().begin(), evaluator.lower().end());
  problem.upper.assign(evaluator.upper().begin(), evaluator.upper().end());
  std::vector<double> point(n);
  problem.objective = [&](const std::vector<double>& x) {
    // pagmo keeps its points in the box; a NaN stays NaN, for the Evaluator to refuse.
    for (std::size_t i = 0; i < n; ++i)
      point[i] = std::clamp(x[i], problem.lower[i], problem.upper[i]);
    return evaluator(point);
  };
  problem.remaining = [&] { return evaluator.remaining(); };
  try {
    return "pagmo: " + pagmo_adapter::minimize(settings, problem, seed);
  } catch (const pagmo_adapter::Refusal& refusal) {
    throw std::runtime_error(id() + ": " + refusal.what());
  }
}

}  // namespace gfo
