// pagmo2 behind plain types: the one source of gfobench that includes pagmo (see adapter.hpp).
#include "solvers/pagmo/adapter.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

namespace gfo::pagmo_adapter {

namespace {

// Thrown by the fitness once the objective has thrown (budget spent, target reached, time
// limit, the problem's own error): pagmo unwinds, minimize() rethrows what the objective threw.
struct Halt {};

struct Shared {
  const Problem& problem;
  std::exception_ptr error;
  std::uint64_t evaluations = 0;
};

// pagmo's user-defined problem: one objective, the box, every call to the objective.
struct Udp {
  Shared* shared = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (shared->error) throw Halt{};  // a method that catches and goes on gets nothing more
    try {
      ++shared->evaluations;
      return {shared->problem.objective(x)};
    } catch (...) {
      shared->error = std::current_exception();
      throw Halt{};
    }
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {shared->problem.lower, shared->problem.upper};
  }
  std::string get_name() const { return "gfobench problem"; }
};

// splitmix64 (Steele, Lea and Flood 2014): the 32-bit seeds of each population and algorithm.
class SeedStream {
 public:
  explicit SeedStream(std::uint64_t seed) : state_(seed) {}
  unsigned next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<unsigned>(z ^ (z >> 32));
  }

 private:
  std::uint64_t state_;
};

pagmo::algorithm make_algorithm(const Settings& s, unsigned generations, unsigned seed) {
  switch (s.algorithm) {
    case Algorithm::cmaes:
      return pagmo::algorithm(pagmo::cmaes(generations, s.cc, s.cs, s.c1, s.cmu, s.sigma0, s.ftol,
                                           s.xtol, false, s.force_bounds, seed));
    case Algorithm::xnes:
      return pagmo::algorithm(pagmo::xnes(generations, s.eta_mu, s.eta_sigma, s.eta_b, s.sigma0,
                                          s.ftol, s.xtol, false, s.force_bounds, seed));
    case Algorithm::sade:
      return pagmo::algorithm(
          pagmo::sade(generations, s.variant, s.variant_adptv, s.ftol, s.xtol, false, seed));
    case Algorithm::de1220:
      return pagmo::algorithm(pagmo::de1220(generations, s.allowed_variants, s.variant_adptv,
                                            s.ftol, s.xtol, false, seed));
    case Algorithm::pso:
      return pagmo::algorithm(pagmo::pso(generations, s.omega, s.eta1, s.eta2, s.max_vel,
                                         s.pso_variant, s.neighb_type, s.neighb_param, false,
                                         seed));
    case Algorithm::gaco:
      return pagmo::algorithm(pagmo::gaco(generations, s.ker, s.q, s.oracle, s.acc, s.threshold,
                                          s.n_gen_mark, s.impstop, s.evalstop, s.focus, false,
                                          seed));
    case Algorithm::simulated_annealing:
      return pagmo::algorithm(pagmo::simulated_annealing(s.ts, s.tf, s.n_t_adj, s.n_range_adj,
                                                         s.bin_size, s.start_range, seed));
    case Algorithm::bee_colony:
      return pagmo::algorithm(pagmo::bee_colony(generations, s.limit, seed));
    case Algorithm::sga:
      return pagmo::algorithm(pagmo::sga(generations, s.cr, s.eta_c, s.m, s.param_m, s.param_s,
                                         s.crossover, s.mutation, s.selection, seed));
  }
  throw std::logic_error("unknown pagmo algorithm");
}

}  // namespace

std::string minimize(const Settings& settings, const Problem& problem, std::uint64_t seed) {
  Shared shared{problem, nullptr, 0};
  SeedStream seeds(seed);
  double population = std::max(1u, settings.population);
  try {
    const pagmo::problem prob{Udp{&shared}};
    for (;;) {
      const auto size = static_cast<unsigned>(population);
      pagmo::population pop(prob, size, seeds.next());
      // Enough generations to spend what is left: every method evaluates at least one point
      // per generation per member but simulated annealing, whose run length is fixed by its
      // settings (n_T_adj n_range_adj bin_size dimension evaluations).
      const std::uint64_t generations = problem.remaining() / size + 2;
      const auto gen = static_cast<unsigned>(std::min<std::uint64_t>(generations, UINT_MAX));
      // Each run evaluates its new population first, so the loop always advances the budget.
      pop = make_algorithm(settings, gen, seeds.next()).evolve(pop);
      if (!settings.restarts)
        return "the run ended by itself after " + std::to_string(shared.evaluations) +
               " evaluations (restarts off)";
      population = std::min<double>(std::floor(population * settings.population_increase),
                                    settings.max_population);
    }
  } catch (const Halt&) {
    std::rethrow_exception(shared.error);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& error) {
    if (shared.error) std::rethrow_exception(shared.error);
    throw Refusal(std::string("pagmo refused: ") + error.what());
  }
}

}  // namespace gfo::pagmo_adapter
