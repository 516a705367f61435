#include <gfo/solvers/pagmo_solver.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/pagmo/adapter.hpp"

namespace gfo {

std::string_view pagmo_solver_id(PagmoMethod method) {
  const std::string_view id = name_of<PagmoMethod>(kPagmoSolverIds, method);
  return id.empty() ? "pagmo-unknown" : id;
}

std::size_t PagmoOptions::default_population(std::size_t n) const {
  switch (method) {
    case PagmoMethod::cmaes:
    case PagmoMethod::xnes:
      return std::max<std::size_t>(
          5, 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(static_cast<double>(n)))));
    case PagmoMethod::gaco:
      return static_cast<std::size_t>(ker);
    case PagmoMethod::sa:
      return 1;
    default:
      return 20;
  }
}

namespace {

using O = PagmoOptions;

// The smallest population pagmo 2.18 accepts for each method.
std::size_t minimum_population(const PagmoOptions& options) {
  switch (options.method) {
    case PagmoMethod::cmaes:
    case PagmoMethod::xnes:
      return 5;
    case PagmoMethod::sade:
    case PagmoMethod::de1220:
      return 7;
    case PagmoMethod::gaco:
      return static_cast<std::size_t>(options.ker);
    case PagmoMethod::abc:
    case PagmoMethod::sga:
      return 2;
    default:
      return 1;
  }
}

// A learning rate: -1 (pagmo's default) or in [0, 1].
void rate(OptionTable<O>& t, double O::*field, const char* name, const char* description) {
  t.option(field, name, description).range(-1.0, 1.0);
  t.check(name, "-1 or in [0, 1]", [field](const O& o) { return o.*field == -1 || o.*field >= 0; });
}

OptionTable<O> make_option_table(PagmoMethod method) {
  OptionTable<O> t{std::string(pagmo_solver_id(method))};
  t.option(&O::population, "population",
           "points per generation (simulated annealing: starting points); 0: the method's default "
           "(CMA-ES, xNES 4 + floor(3 ln n), GACO ker, simulated annealing 1, others 20)")
      .range(0, O::kMaxPopulation);
  t.option(&O::restarts, "restarts", "start a new population when a run ends by itself");
  t.option(&O::population_increase, "population_increase",
           "factor of the population at each restart (2 with CMA-ES: IPOP)")
      .range(1.0, 100.0);
  switch (method) {
    case PagmoMethod::cmaes:
      rate(t, &O::cc, "cc", "backward time horizon of the evolution path; -1: pagmo's default");
      rate(t, &O::cs, "cs", "step-size cumulation; -1: pagmo's default");
      rate(t, &O::c1, "c1", "rank-one learning rate; -1: pagmo's default");
      rate(t, &O::cmu, "cmu", "rank-mu learning rate; -1: pagmo's default");
      t.option(&O::sigma0, "sigma0", "initial step size, a fraction of the box (pagmo: 0.5)")
          .above(0.0)
          .at_most(1.0);
      break;
    case PagmoMethod::xnes:
      rate(t, &O::eta_mu, "eta_mu", "learning rate of the mean; -1: pagmo's default");
      rate(t, &O::eta_sigma, "eta_sigma", "learning rate of the step size; -1: pagmo's default");
      rate(t, &O::eta_b, "eta_b", "learning rate of the shape; -1: pagmo's default");
      t.option(&O::xnes_sigma0, "sigma0",
               "initial step size, a fraction of the box; -1: pagmo's default")
          .range(-1.0, 1.0);
      t.check("sigma0", "-1 or in (0, 1]",
              [](const O& o) { return o.xnes_sigma0 == -1 || o.xnes_sigma0 > 0; });
      break;
    case PagmoMethod::sade:
      t.option(&O::variant, "variant", "mutation variant (pagmo's list, 1-18; 2: rand/1/exp)")
          .range(1, 18);
      break;
    case PagmoMethod::de1220:
      t.option(&O::allowed_variants, "allowed_variants", kPagmoDeVariants,
               "variants adapted among: pagmo (2, 3, 7, 10, 13, 14, 15, 16) or all (1-18)");
      break;
    case PagmoMethod::pso:
      t.option(&O::omega, "omega", "inertia weight (or constriction factor)").range(0.0, 1.0);
      t.option(&O::eta1, "eta1", "social component").range(0.0, 4.0);
      t.option(&O::eta2, "eta2", "cognitive component").range(0.0, 4.0);
      t.option(&O::max_vel, "max_vel", "largest velocity, a fraction of the box")
          .above(0.0)
          .at_most(1.0);
      t.option(&O::pso_variant, "variant", "pagmo's PSO variant, 1-6 (5: constriction)")
          .range(1, 6);
      t.option(&O::neighb_type, "neighb_type",
               "swarm topology: 1 gbest, 2 lbest, 3 Von Neumann, 4 adaptive random")
          .range(1, 4);
      t.option(&O::neighb_param, "neighb_param", "neighbourhood size").range(1, O::kMaxPopulation);
      break;
    case PagmoMethod::gaco:
      t.option(&O::ker, "ker", "solutions kept in the archive (population at least this)")
          .range(1, O::kMaxPopulation);
      t.option(&O::q, "q", "convergence speed (weight of the best solutions)").at_least(0.0);
      t.option(&O::oracle, "oracle", "oracle parameter of the penalty (0: off)").at_least(0.0);
      t.option(&O::acc, "acc", "accuracy of the standard deviations' reduction").at_least(0.0);
      t.option(&O::threshold, "threshold", "generation from which q drops to 0.01")
          .range(1, 1 << 30);
      t.option(&O::n_gen_mark, "n_gen_mark", "standard deviations' convergence speed")
          .range(1, 1 << 30);
      t.option(&O::impstop, "impstop", "stop after this many generations without improvement")
          .range(1, 1 << 30);
      t.option(&O::evalstop, "evalstop", "stop after this many evaluations without improvement")
          .range(1, 1 << 30);
      t.option(&O::focus, "focus", "focus on the best solution (0: off)").at_least(0.0);
      t.check("population", "0 or at least ker",
              [](const O& o) { return o.population == 0 || o.population >= o.ker; });
      break;
    case PagmoMethod::sa:
      t.option(&O::ts, "ts", "starting temperature").above(0.0);
      t.option(&O::tf, "tf", "final temperature").above(0.0);
      t.check("tf", "below ts", [](const O& o) { return o.tf < o.ts; });
      t.option(&O::n_t_adj, "n_T_adj", "temperature adjustments").range(1, 1 << 20);
      t.option(&O::n_range_adj, "n_range_adj", "range adjustments per temperature")
          .range(1, 1 << 20);
      t.option(&O::bin_size, "bin_size", "moves between range adjustments").range(1, 1 << 20);
      t.option(&O::start_range, "start_range", "starting range of the moves, a fraction of the box")
          .above(0.0)
          .at_most(1.0);
      break;
    case PagmoMethod::abc:
      t.option(&O::limit, "limit", "trials before a food source is abandoned").range(1, 1 << 30);
      break;
    case PagmoMethod::sga:
      t.option(&O::cr, "cr", "crossover probability").range(0.0, 1.0);
      t.option(&O::eta_c, "eta_c", "distribution index of sbx crossover").range(1.0, 100.0);
      t.option(&O::m, "m", "mutation probability").range(0.0, 1.0);
      t.option(&O::param_m, "param_m",
               "mutation parameter (polynomial: index, 1-100; "
               "gaussian, uniform: width, 0-1)")
          .range(0.0, 100.0);
      t.option(&O::param_s, "param_s", "selection parameter (tournament size or kept best)")
          .range(1, O::kMaxPopulation);
      t.option(&O::crossover, "crossover", kPagmoCrossovers, "crossover operator");
      t.option(&O::mutation, "mutation", kPagmoMutations, "mutation operator");
      t.option(&O::selection, "selection", kPagmoSelections, "selection operator");
      break;
  }
  if (method == PagmoMethod::cmaes || method == PagmoMethod::xnes) {
    t.option(&O::force_bounds, "force_bounds",
             "keep samples in the box (off: pagmo samples outside, gfobench clamps them)");
  }
  if (method == PagmoMethod::cmaes || method == PagmoMethod::xnes || method == PagmoMethod::sade ||
      method == PagmoMethod::de1220) {
    t.option(&O::ftol, "ftol", "stop a run when the population's values span less (pagmo: 1e-6)")
        .at_least(0.0);
    t.option(&O::xtol, "xtol", "stop a run when the population's points span less (pagmo: 1e-6)")
        .at_least(0.0);
  }
  if (method == PagmoMethod::sade || method == PagmoMethod::de1220)
    t.option(&O::variant_adptv, "variant_adptv", "parameter adaptation: 1 jDE, 2 iDE").range(1, 2);
  return t;
}

pagmo_adapter::Settings to_settings(const PagmoOptions& o, std::size_t n) {
  using pagmo_adapter::Algorithm;
  pagmo_adapter::Settings s;
  constexpr Algorithm kAlgorithms[] = {Algorithm::cmaes,
                                       Algorithm::xnes,
                                       Algorithm::sade,
                                       Algorithm::de1220,
                                       Algorithm::pso,
                                       Algorithm::gaco,
                                       Algorithm::simulated_annealing,
                                       Algorithm::bee_colony,
                                       Algorithm::sga};
  s.algorithm = kAlgorithms[static_cast<std::size_t>(o.method)];
  const auto u = [](long long value) { return static_cast<unsigned>(value); };
  s.population = static_cast<unsigned>(o.population_at(n));
  s.restarts = o.restarts;
  s.population_increase = o.population_increase;
  s.max_population = static_cast<unsigned>(PagmoOptions::kMaxPopulation);
  s.cc = o.cc, s.cs = o.cs, s.c1 = o.c1, s.cmu = o.cmu;
  s.sigma0 = o.method == PagmoMethod::xnes ? o.xnes_sigma0 : o.sigma0;
  s.eta_mu = o.eta_mu, s.eta_sigma = o.eta_sigma, s.eta_b = o.eta_b;
  s.ftol = o.ftol, s.xtol = o.xtol, s.force_bounds = o.force_bounds;
  s.variant = u(o.variant), s.variant_adptv = u(o.variant_adptv);
  if (o.allowed_variants == PagmoDeVariants::pagmo) {
    s.allowed_variants = {2, 3, 7, 10, 13, 14, 15, 16};  // pagmo's de1220_statics
  } else {
    for (unsigned v = 1; v <= 18; ++v)
      s.allowed_variants.push_back(v);
  }
  s.omega = o.omega, s.eta1 = o.eta1, s.eta2 = o.eta2, s.max_vel = o.max_vel;
  s.pso_variant = u(o.pso_variant), s.neighb_type = u(o.neighb_type);
  s.neighb_param = u(o.neighb_param);
  s.ker = u(o.ker), s.q = o.q, s.oracle = o.oracle, s.acc = o.acc;
  s.threshold = u(o.threshold), s.n_gen_mark = u(o.n_gen_mark);
  s.impstop = u(o.impstop), s.evalstop = u(o.evalstop), s.focus = o.focus;
  s.ts = o.ts, s.tf = o.tf, s.n_t_adj = u(o.n_t_adj), s.n_range_adj = u(o.n_range_adj);
  s.bin_size = u(o.bin_size), s.start_range = o.start_range;
  s.limit = u(o.limit);
  s.cr = o.cr, s.eta_c = o.eta_c, s.m = o.m, s.param_m = o.param_m, s.param_s = u(o.param_s);
  s.crossover = std::string(name_of<PagmoCrossover>(kPagmoCrossovers, o.crossover));
  s.mutation = std::string(name_of<PagmoMutation>(kPagmoMutations, o.mutation));
  s.selection = std::string(name_of<PagmoSelection>(kPagmoSelections, o.selection));
  return s;
}

}  // namespace

const OptionTable<PagmoOptions>& PagmoOptions::table(PagmoMethod method) {
  static const std::vector<OptionTable<PagmoOptions>> tables = [] {
    std::vector<OptionTable<PagmoOptions>> made;
    for (const auto& entry : kPagmoSolverIds)
      made.push_back(make_option_table(entry.value));
    return made;
  }();
  for (std::size_t i = 0; i < std::size(kPagmoSolverIds); ++i)
    if (kPagmoSolverIds[i].value == method) return tables[i];
  throw std::logic_error("unknown PagmoMethod");
}

namespace {
ParameterMap checked_pagmo_options(const PagmoOptions& options) {
  const auto& table = PagmoOptions::table(options.method);
  table.validate(options);
  return table.to_map(options);
}
}  // namespace

PagmoSolver::PagmoSolver(const PagmoOptions& options)
    : Solver(std::string(pagmo_solver_id(options.method)), checked_pagmo_options(options)),
      options_(options) {}

std::optional<std::string> PagmoSolver::precheck(std::size_t dimension) const {
  const std::string id(pagmo_solver_id(options_.method));
  const std::size_t population = options_.population_at(dimension);
  const std::size_t least = minimum_population(options_);
  if (population < least)
    return id + ": population is " + std::to_string(population) + "; pagmo's " +
           std::string(id.substr(6)) + " needs at least " + std::to_string(least);
  // Points and values, twice (pagmo copies the population into each evolve), and CMA-ES's
  // and xNES's n x n matrices.
  const double n = static_cast<double>(dimension);
  double bytes = 2.0 * static_cast<double>(population) * (n + 2.0) * 8.0;
  if (options_.method == PagmoMethod::cmaes || options_.method == PagmoMethod::xnes)
    bytes += 6.0 * n * n * 8.0;
  return memory_precheck(id, "population", std::to_string(population), bytes);
}

std::string PagmoSolver::minimize(Evaluator& evaluator, std::uint64_t seed) const {
  const std::size_t n = evaluator.dimension();
  const pagmo_adapter::Settings settings = to_settings(options_, n);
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
    throw std::runtime_error(std::string(pagmo_solver_id(options_.method)) + ": " + refusal.what());
  }
}

}  // namespace gfo
