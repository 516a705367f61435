// pagmo2's algorithms (Biscani and Izzo 2020, "A parallel global multiobjective framework for
// optimization: pagmo", JOSS 5(53) 2338; Debian's libpagmo 2.18) behind gfo::Solver, as a user
// of that library gets them: pagmo-cmaes (Hansen 2006), pagmo-xnes (Glasmachers et al. 2010),
// pagmo-sade (self-adaptive DE, jDE/iDE), pagmo-de1220 (pagmo's DE with self-adapted variant),
// pagmo-pso (Poli et al. 2007), pagmo-gaco (extended ant colony, Schlueter et al. 2009),
// pagmo-sa (Corana's simulated annealing, 1987), pagmo-abc (artificial bee colony, Karaboga
// and Basturk 2007), pagmo-sga (simple genetic algorithm). They are a family of solvers
// (method_family.hpp) whose methods, with their ids and options, are listed in pagmo_methods.hpp.
//
// Contract:
// - Every point pagmo evaluates goes through the Evaluator, one evaluation each (the initial
//   population included), so the budget is exact and the trace comparable. When the Evaluator
//   ends the run (budget, target, time) or the problem throws, pagmo's fitness throws a private
//   exception that unwinds pagmo and is caught in the adapter, which rethrows what the Evaluator
//   or the problem threw: the run ends where it was, its best point is the Evaluator's.
// - Runs and generations: pagmo's evolve() runs a fixed number of generations; each run here is
//   one evolve() with a new population of `population` points, uniform in the box
//   (pagmo::population(problem, size, seed)), and generations enough to spend the remaining
//   budget (remaining / population + 2). A run ends when the budget does or when the method
//   stops by its own rule (CMA-ES, xNES, SaDE, DE1220: ftol and xtol; GACO: impstop, evalstop;
//   simulated annealing: after its n_T_adj * n_range_adj * bin_size * n evaluations). With
//   `restarts` (the default) the next run starts from a new uniform population of
//   floor(population * population_increase) points (1: same size; 2 with CMA-ES: IPOP, Auger
//   and Hansen 2005); without, the solver returns after the first run. Methods without a
//   stopping rule of their own (PSO, ABC, SGA) spend the whole budget in the first run.
// - Seeds: the population and each algorithm take 32-bit seeds from a splitmix64 stream seeded
//   with the run's seed: the same seed gives the same run. pagmo's library is compiled by Debian
//   for generic x86-64 and the adapter (solvers/pagmo/adapter.cpp) is compiled without
//   -march=native, so the run is also the same bit for bit on any x86-64 CPU.
// - Bounds: CMA-ES and xNES get force_bounds = true (pagmo then never asks for a point outside
//   the box; off, a sample outside is clamped to the box before evaluation, the method sees the
//   value of the clamped point). The others keep their points in the box.
// - Constraints: none of these methods is given the constraints (pagmo's GACO could take them,
//   but the nine share one scheme); on a constrained problem they minimise the Evaluator's
//   penalised value f + kPenaltyWeight * sum(max(0, g_i)) (evaluator.hpp), as NLopt's
//   unconstrained methods do.
// - pagmo's refusals (a population below what the method needs) are found by precheck where
//   known, and otherwise end the trial as failed with pagmo's message.
#pragma once

#include <functional>

#include <gfo/solvers/method_family.hpp>
#include <gfo/solvers/pagmo_methods.hpp>
#include <gfo/solvers/solver.hpp>

namespace gfo {

// The engine of every pagmo method.
class PagmoSolver : public Solver {
 public:
  // Sets the adapter's settings of a method's options, the population as given (0: the
  // method's default).
  using Plan = std::function<void(pagmo_adapter::Settings&)>;

  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override;
  // The populations pagmo refuses (below 5 for CMA-ES and xNES, 7 for SaDE and DE1220, ker for
  // GACO, 2 for ABC and SGA) and the population's memory.
  std::optional<std::string> precheck(std::size_t dimension) const override;

 protected:
  PagmoSolver(std::string id, ParameterMap options, Plan plan)
      : Solver(std::move(id), std::move(options)), plan_(std::move(plan)) {}

 private:
  Plan plan_;
};

struct PagmoFamily {
  static constexpr std::string_view name = "pagmo";
  using Engine = PagmoSolver;
  using Methods = PagmoMethods;

  template <typename M>
  static PagmoSolver::Plan plan(const typename M::Options& options) {
    return [options](pagmo_adapter::Settings& settings) {
      configure_runs(options, settings);
      M::configure(options, settings);
    };
  }
};

// The solver of a pagmo method M, as PagmoSolverFor<PagmoCmaes>(options).
template <typename Method>
using PagmoSolverFor = FamilySolver<PagmoFamily, Method>;

}  // namespace gfo
