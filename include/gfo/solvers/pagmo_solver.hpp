// pagmo2's algorithms (Biscani and Izzo 2020, "A parallel global multiobjective framework for
// optimization: pagmo", JOSS 5(53) 2338; Debian's libpagmo 2.18) behind gfo::Solver, as a user
// of that library gets them: pagmo-cmaes (Hansen 2006), pagmo-xnes (Glasmachers et al. 2010),
// pagmo-sade (self-adaptive DE, jDE/iDE), pagmo-de1220 (pagmo's DE with self-adapted variant),
// pagmo-pso (Poli et al. 2007), pagmo-gaco (extended ant colony, Schlueter et al. 2009),
// pagmo-sa (Corana's simulated annealing, 1987), pagmo-abc (artificial bee colony, Karaboga
// and Basturk 2007), pagmo-sga (simple genetic algorithm).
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

#include <gfo/solvers/solver.hpp>

namespace gfo {

enum class PagmoMethod { cmaes, xnes, sade, de1220, pso, gaco, sa, abc, sga };

inline constexpr EnumName<PagmoMethod> kPagmoSolverIds[] = {
    {PagmoMethod::cmaes, "pagmo-cmaes"}, {PagmoMethod::xnes, "pagmo-xnes"},
    {PagmoMethod::sade, "pagmo-sade"},   {PagmoMethod::de1220, "pagmo-de1220"},
    {PagmoMethod::pso, "pagmo-pso"},     {PagmoMethod::gaco, "pagmo-gaco"},
    {PagmoMethod::sa, "pagmo-sa"},       {PagmoMethod::abc, "pagmo-abc"},
    {PagmoMethod::sga, "pagmo-sga"},
};

std::string_view pagmo_solver_id(PagmoMethod method);

enum class PagmoDeVariants { pagmo, all };
inline constexpr EnumName<PagmoDeVariants> kPagmoDeVariants[] = {{PagmoDeVariants::pagmo, "pagmo"},
                                                                 {PagmoDeVariants::all, "all"}};
enum class PagmoCrossover { exponential, binomial, single, sbx };
inline constexpr EnumName<PagmoCrossover> kPagmoCrossovers[] = {
    {PagmoCrossover::exponential, "exponential"},
    {PagmoCrossover::binomial, "binomial"},
    {PagmoCrossover::single, "single"},
    {PagmoCrossover::sbx, "sbx"}};
enum class PagmoMutation { polynomial, gaussian, uniform };
inline constexpr EnumName<PagmoMutation> kPagmoMutations[] = {
    {PagmoMutation::polynomial, "polynomial"},
    {PagmoMutation::gaussian, "gaussian"},
    {PagmoMutation::uniform, "uniform"}};
enum class PagmoSelection { tournament, truncated };
inline constexpr EnumName<PagmoSelection> kPagmoSelections[] = {
    {PagmoSelection::tournament, "tournament"}, {PagmoSelection::truncated, "truncated"}};

// The settings of all nine methods, by pagmo's names and with pagmo's defaults but where noted;
// each method's table (table(method)) lists only its own.
struct PagmoOptions {
  explicit PagmoOptions(PagmoMethod method_ = PagmoMethod::cmaes) : method(method_) {}

  PagmoMethod method;              // not an option: fixed by the solver id
  long long population = 0;        // 0: the method's default (default_population)
  bool restarts = true;            // a new population when a run ends by itself
  double population_increase = 1;  // factor of the population at each restart
  // CMA-ES: -1 takes pagmo's (Hansen's) defaults. sigma0 0.3 of the box (pagmo: 0.5), ftol and
  // xtol 1e-12 (pagmo: 1e-6, which ends runs near f = 1e-6, far above the robot cases' 1e-12).
  double cc = -1, cs = -1, c1 = -1, cmu = -1, sigma0 = 0.3;
  double ftol = 1e-12, xtol = 1e-12;
  bool force_bounds = true;
  // xNES: -1 takes pagmo's defaults (sigma0 -1: pagmo's choice from the box).
  double eta_mu = -1, eta_sigma = -1, eta_b = -1, xnes_sigma0 = -1;
  // SaDE: mutation variant 1-18 (2: rand/1/exp), adaptation 1 (jDE) or 2 (iDE); DE1220 the same
  // adaptation and the variants it chooses among.
  long long variant = 2, variant_adptv = 1;
  PagmoDeVariants allowed_variants = PagmoDeVariants::pagmo;
  // PSO
  double omega = 0.7298, eta1 = 2.05, eta2 = 2.05, max_vel = 0.5;
  long long pso_variant = 5, neighb_type = 2, neighb_param = 4;
  // GACO
  long long ker = 63;
  double q = 1.0, oracle = 0.0, acc = 0.01;
  long long threshold = 1, n_gen_mark = 7, impstop = 100000, evalstop = 100000;
  double focus = 0.0;
  // simulated annealing
  double ts = 10.0, tf = 0.1;
  long long n_t_adj = 10, n_range_adj = 1, bin_size = 20;
  double start_range = 1.0;
  // ABC
  long long limit = 20;
  // SGA
  double cr = 0.9, eta_c = 1.0, m = 0.02, param_m = 1.0;
  long long param_s = 2;
  PagmoCrossover crossover = PagmoCrossover::exponential;
  PagmoMutation mutation = PagmoMutation::polynomial;
  PagmoSelection selection = PagmoSelection::tournament;

  static constexpr long long kMaxPopulation = 1 << 20;

  // The population used at dimension n when `population` is 0: CMA-ES and xNES 4 + floor(3 ln n)
  // (at least 5, pagmo's minimum), GACO ker, simulated annealing 1, the others 20.
  std::size_t default_population(std::size_t n) const;
  std::size_t population_at(std::size_t n) const {
    return population > 0 ? static_cast<std::size_t>(population) : default_population(n);
  }
  static const OptionTable<PagmoOptions>& table(PagmoMethod method);
  bool operator==(const PagmoOptions&) const = default;
};

class PagmoSolver : public Solver {
 public:
  explicit PagmoSolver(const PagmoOptions& options);
  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override;
  // The populations pagmo refuses (below 5 for CMA-ES and xNES, 7 for SaDE and DE1220, ker for
  // GACO, 2 for ABC and SGA) and the population's memory.
  std::optional<std::string> precheck(std::size_t dimension) const override;

 private:
  PagmoOptions options_;
};

template <PagmoMethod kMethod>
class PagmoSolverFor final : public PagmoSolver {
 public:
  struct Options : PagmoOptions {
    Options() : PagmoOptions(kMethod) {}
    static const OptionTable<PagmoOptions>& table() { return PagmoOptions::table(kMethod); }
  };
  explicit PagmoSolverFor(const Options& options = {}) : PagmoSolver(options) {}
};

using PagmoCmaes = PagmoSolverFor<PagmoMethod::cmaes>;
using PagmoXnes = PagmoSolverFor<PagmoMethod::xnes>;
using PagmoSade = PagmoSolverFor<PagmoMethod::sade>;
using PagmoDe1220 = PagmoSolverFor<PagmoMethod::de1220>;
using PagmoPso = PagmoSolverFor<PagmoMethod::pso>;
using PagmoGaco = PagmoSolverFor<PagmoMethod::gaco>;
using PagmoSa = PagmoSolverFor<PagmoMethod::sa>;
using PagmoAbc = PagmoSolverFor<PagmoMethod::abc>;
using PagmoSga = PagmoSolverFor<PagmoMethod::sga>;

}  // namespace gfo
