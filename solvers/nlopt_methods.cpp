// The options of NLopt's methods: names, rules and meanings (options.hpp).
#include <gfo/solvers/nlopt_methods.hpp>

namespace gfo {

namespace {

template <typename O>
void declare_tolerances(OptionTable<O>& t) {
  t.option(&O::xtol_rel, "xtol_rel",
           "stop when a step changes x by less than this fraction; 0 = off")
      .at_least(0.0);
  t.option(&O::ftol_rel, "ftol_rel",
           "stop when a step changes f by less than this fraction; 0 = off")
      .at_least(0.0);
}

// The absolute tolerance and first step of a local run.
template <typename O>
void declare_local_steps(OptionTable<O>& t) {
  t.option(&O::xtol_abs, "xtol_abs",
           "stop a local run when a step changes every x_i by less than this fraction of "
           "its side of the box; 0 = off")
      .range(0.0, 1.0);
  t.option(&O::initial_step, "initial_step",
           "first step of a local run, a fraction of each side of the box; 0 = NLopt's")
      .range(0.0, 1.0);
}

}  // namespace

void NloptPopulationMethod::declare(OptionTable<Options>& t) {
  t.option(&Options::population, "population",
           "population size (ESCH: parents, with 1.5 times as many offspring); 0 = "
           "NLopt's default (CRS2: 10(n+1), ISRES: 20(n+1), ESCH: 40)")
      .range(0, kNloptMaxPopulation);
  declare_tolerances(t);
}

void NloptDirectMethod::declare(OptionTable<Options>& t) {
  declare_tolerances(t);
}

void NloptLocalMethod::declare(OptionTable<Options>& t) {
  declare_tolerances(t);
  declare_local_steps(t);
  t.option(&Options::restarts, "restarts",
           "restart from a uniform point in the box each time a run converges");
}

void NloptMlslLds::declare(OptionTable<Options>& t) {
  t.option(&Options::population, "population",
           "random (low-discrepancy) points per MLSL iteration; 0 = NLopt's default (4)")
      .range(0, kNloptMaxPopulation);
  declare_tolerances(t);
  declare_local_steps(t);
  t.option(&Options::local_method, "local_method", kNloptLocals,
           "the local method MLSL runs from its starting points");
}

}  // namespace gfo
