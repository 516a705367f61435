// pagmo2's methods: their options' names, rules and meanings (options.hpp), and the settings of
// pagmo's algorithms they give.
#include <gfo/solvers/pagmo_methods.hpp>

#include <string>

#include "solvers/pagmo/adapter.hpp"

namespace gfo {

namespace {

using pagmo_adapter::Algorithm;
using pagmo_adapter::Settings;

unsigned u(long long value) {
  return static_cast<unsigned>(value);
}

// Every method's first options.
template <typename O>
void declare_runs(OptionTable<O>& t) {
  t.option(&O::population, "population",
           "points per generation (simulated annealing: starting points); 0: the method's default "
           "(CMA-ES, xNES 4 + floor(3 ln n), GACO ker, simulated annealing 1, others 20)")
      .range(0, kPagmoMaxPopulation);
  t.option(&O::restarts, "restarts", "start a new population when a run ends by itself");
  t.option(&O::population_increase, "population_increase",
           "factor of the population at each restart (2 with CMA-ES: IPOP)")
      .range(1.0, 100.0);
}

template <typename O>
void declare_force_bounds(OptionTable<O>& t) {
  t.option(&O::force_bounds, "force_bounds",
           "keep samples in the box (off: pagmo samples outside, gfobench clamps them)");
}

template <typename O>
void declare_tolerances(OptionTable<O>& t) {
  t.option(&O::ftol, "ftol", "stop a run when the population's values span less (pagmo: 1e-6)")
      .at_least(0.0);
  t.option(&O::xtol, "xtol", "stop a run when the population's points span less (pagmo: 1e-6)")
      .at_least(0.0);
}

template <typename O>
void declare_variant_adaptation(OptionTable<O>& t) {
  t.option(&O::variant_adptv, "variant_adptv", "parameter adaptation: 1 jDE, 2 iDE").range(1, 2);
}

// A learning rate: -1 (pagmo's default) or in [0, 1].
template <typename O>
void rate(OptionTable<O>& t, double O::*field, const char* name, const char* description) {
  t.option(field, name, description).range(-1.0, 1.0);
  t.check(name, "-1 or in [0, 1]", [field](const O& o) { return o.*field == -1 || o.*field >= 0; });
}

void configure_tolerances(const PagmoTolerances& o, Settings& s) {
  s.ftol = o.ftol;
  s.xtol = o.xtol;
}

}  // namespace

void configure_runs(const PagmoRunOptions& o, Settings& s) {
  // 0 stays 0 here: the engine resolves the method's default at the problem's dimension.
  s.population = u(o.population);
  s.restarts = o.restarts;
  s.population_increase = o.population_increase;
}

void PagmoCmaes::declare(OptionTable<Options>& t) {
  declare_runs(t);
  rate(t, &Options::cc, "cc", "backward time horizon of the evolution path; -1: pagmo's default");
  rate(t, &Options::cs, "cs", "step-size cumulation; -1: pagmo's default");
  rate(t, &Options::c1, "c1", "rank-one learning rate; -1: pagmo's default");
  rate(t, &Options::cmu, "cmu", "rank-mu learning rate; -1: pagmo's default");
  t.option(&Options::sigma0, "sigma0", "initial step size, a fraction of the box (pagmo: 0.5)")
      .above(0.0)
      .at_most(1.0);
  declare_force_bounds(t);
  declare_tolerances(t);
}

void PagmoCmaes::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::cmaes;
  s.cc = o.cc, s.cs = o.cs, s.c1 = o.c1, s.cmu = o.cmu, s.sigma0 = o.sigma0;
  s.force_bounds = o.force_bounds;
  configure_tolerances(o, s);
}

void PagmoXnes::declare(OptionTable<Options>& t) {
  declare_runs(t);
  rate(t, &Options::eta_mu, "eta_mu", "learning rate of the mean; -1: pagmo's default");
  rate(t, &Options::eta_sigma, "eta_sigma", "learning rate of the step size; -1: pagmo's default");
  rate(t, &Options::eta_b, "eta_b", "learning rate of the shape; -1: pagmo's default");
  t.option(&Options::sigma0, "sigma0",
           "initial step size, a fraction of the box; -1: pagmo's default")
      .range(-1.0, 1.0);
  t.check("sigma0", "-1 or in (0, 1]",
          [](const Options& o) { return o.sigma0 == -1 || o.sigma0 > 0; });
  declare_force_bounds(t);
  declare_tolerances(t);
}

void PagmoXnes::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::xnes;
  s.eta_mu = o.eta_mu, s.eta_sigma = o.eta_sigma, s.eta_b = o.eta_b, s.sigma0 = o.sigma0;
  s.force_bounds = o.force_bounds;
  configure_tolerances(o, s);
}

void PagmoSade::declare(OptionTable<Options>& t) {
  declare_runs(t);
  t.option(&Options::variant, "variant", "mutation variant (pagmo's list, 1-18; 2: rand/1/exp)")
      .range(1, 18);
  declare_tolerances(t);
  declare_variant_adaptation(t);
}

void PagmoSade::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::sade;
  s.variant = u(o.variant), s.variant_adptv = u(o.variant_adptv);
  configure_tolerances(o, s);
}

void PagmoDe1220::declare(OptionTable<Options>& t) {
  declare_runs(t);
  t.option(&Options::allowed_variants, "allowed_variants", kPagmoDeVariants,
           "variants adapted among: pagmo (2, 3, 7, 10, 13, 14, 15, 16) or all (1-18)");
  declare_tolerances(t);
  declare_variant_adaptation(t);
}

void PagmoDe1220::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::de1220;
  if (o.allowed_variants == PagmoDeVariants::pagmo) {
    s.allowed_variants = {2, 3, 7, 10, 13, 14, 15, 16};  // pagmo's de1220_statics
  } else {
    for (unsigned v = 1; v <= 18; ++v)
      s.allowed_variants.push_back(v);
  }
  s.variant_adptv = u(o.variant_adptv);
  configure_tolerances(o, s);
}

void PagmoPso::declare(OptionTable<Options>& t) {
  declare_runs(t);
  t.option(&Options::omega, "omega", "inertia weight (or constriction factor)").range(0.0, 1.0);
  t.option(&Options::eta1, "eta1", "social component").range(0.0, 4.0);
  t.option(&Options::eta2, "eta2", "cognitive component").range(0.0, 4.0);
  t.option(&Options::max_vel, "max_vel", "largest velocity, a fraction of the box")
      .above(0.0)
      .at_most(1.0);
  t.option(&Options::variant, "variant", "pagmo's PSO variant, 1-6 (5: constriction)").range(1, 6);
  t.option(&Options::neighb_type, "neighb_type",
           "swarm topology: 1 gbest, 2 lbest, 3 Von Neumann, 4 adaptive random")
      .range(1, 4);
  t.option(&Options::neighb_param, "neighb_param", "neighbourhood size")
      .range(1, kPagmoMaxPopulation);
  // pagmo's lbest ring links each particle to neighb_param / 2 on each side; with none its
  // best-neighbour search reads past an empty list (a crash, not an exception).
  t.check("neighb_param", "at least 2 with neighb_type 2 (lbest: neighb_param / 2 on each side)",
          [](const Options& o) { return o.neighb_type != 2 || o.neighb_param >= 2; });
}

void PagmoPso::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::pso;
  s.omega = o.omega, s.eta1 = o.eta1, s.eta2 = o.eta2, s.max_vel = o.max_vel;
  s.pso_variant = u(o.variant), s.neighb_type = u(o.neighb_type);
  s.neighb_param = u(o.neighb_param);
}

void PagmoGaco::declare(OptionTable<Options>& t) {
  declare_runs(t);
  t.option(&Options::ker, "ker", "solutions kept in the archive (population at least this)")
      .range(1, kPagmoMaxPopulation);
  t.option(&Options::q, "q", "convergence speed (weight of the best solutions)").at_least(0.0);
  t.option(&Options::oracle, "oracle", "oracle parameter of the penalty (0: off)").at_least(0.0);
  t.option(&Options::acc, "acc", "accuracy of the standard deviations' reduction").at_least(0.0);
  t.option(&Options::threshold, "threshold", "generation from which q drops to 0.01")
      .range(1, 1 << 30);
  t.option(&Options::n_gen_mark, "n_gen_mark", "standard deviations' convergence speed")
      .range(1, 1 << 30);
  t.option(&Options::impstop, "impstop", "stop after this many generations without improvement")
      .range(1, 1 << 30);
  t.option(&Options::evalstop, "evalstop", "stop after this many evaluations without improvement")
      .range(1, 1 << 30);
  t.option(&Options::focus, "focus", "focus on the best solution (0: off)").at_least(0.0);
  t.check("population", "0 or at least ker",
          [](const Options& o) { return o.population == 0 || o.population >= o.ker; });
}

void PagmoGaco::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::gaco;
  s.ker = u(o.ker), s.q = o.q, s.oracle = o.oracle, s.acc = o.acc;
  s.threshold = u(o.threshold), s.n_gen_mark = u(o.n_gen_mark);
  s.impstop = u(o.impstop), s.evalstop = u(o.evalstop), s.focus = o.focus;
}

void PagmoSa::declare(OptionTable<Options>& t) {
  declare_runs(t);
  t.option(&Options::ts, "ts", "starting temperature").above(0.0);
  t.option(&Options::tf, "tf", "final temperature").above(0.0);
  t.check("tf", "below ts", [](const Options& o) { return o.tf < o.ts; });
  t.option(&Options::n_t_adj, "n_T_adj", "temperature adjustments").range(1, 1 << 20);
  t.option(&Options::n_range_adj, "n_range_adj", "range adjustments per temperature")
      .range(1, 1 << 20);
  t.option(&Options::bin_size, "bin_size", "moves between range adjustments").range(1, 1 << 20);
  t.option(&Options::start_range, "start_range",
           "starting range of the moves, a fraction of the box")
      .above(0.0)
      .at_most(1.0);
}

void PagmoSa::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::simulated_annealing;
  s.ts = o.ts, s.tf = o.tf, s.n_t_adj = u(o.n_t_adj), s.n_range_adj = u(o.n_range_adj);
  s.bin_size = u(o.bin_size), s.start_range = o.start_range;
}

void PagmoAbc::declare(OptionTable<Options>& t) {
  declare_runs(t);
  t.option(&Options::limit, "limit", "trials before a food source is abandoned").range(1, 1 << 30);
}

void PagmoAbc::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::bee_colony;
  s.limit = u(o.limit);
}

void PagmoSga::declare(OptionTable<Options>& t) {
  declare_runs(t);
  t.option(&Options::cr, "cr", "crossover probability").range(0.0, 1.0);
  t.option(&Options::eta_c, "eta_c", "distribution index of sbx crossover").range(1.0, 100.0);
  t.option(&Options::m, "m", "mutation probability").range(0.0, 1.0);
  t.option(&Options::param_m, "param_m",
           "mutation parameter (polynomial: index, 1-100; "
           "gaussian, uniform: width, 0-1)")
      .range(0.0, 100.0);
  t.option(&Options::param_s, "param_s", "selection parameter (tournament size or kept best)")
      .range(1, kPagmoMaxPopulation);
  t.option(&Options::crossover, "crossover", kPagmoCrossovers, "crossover operator");
  t.option(&Options::mutation, "mutation", kPagmoMutations, "mutation operator");
  t.option(&Options::selection, "selection", kPagmoSelections, "selection operator");
}

void PagmoSga::configure(const Options& o, Settings& s) {
  s.algorithm = Algorithm::sga;
  s.cr = o.cr, s.eta_c = o.eta_c, s.m = o.m, s.param_m = o.param_m, s.param_s = u(o.param_s);
  s.crossover = std::string(name_of<PagmoCrossover>(kPagmoCrossovers, o.crossover));
  s.mutation = std::string(name_of<PagmoMutation>(kPagmoMutations, o.mutation));
  s.selection = std::string(name_of<PagmoSelection>(kPagmoSelections, o.selection));
}

}  // namespace gfo
