// NLopt's derivative-free methods behind gfo::Solver, a family of solvers (method_family.hpp)
// whose methods, with their ids and options, are listed in nlopt_methods.hpp. Global: CRS2 with
// local mutation (GN_CRS2_LM), ISRES (GN_ISRES), DIRECT (GN_DIRECT), DIRECT-L (GN_DIRECT_L), ESCH
// (GN_ESCH) and MLSL with low-discrepancy (Sobol) starts (G_MLSL_LDS, Kan and Timmer 1987) around a
// local method chosen by option `local_method`. Local: BOBYQA (LN_BOBYQA, Powell 2009), Nelder-Mead
// (LN_NELDERMEAD, Nelder and Mead 1965), Subplex (LN_SBPLX, Rowan 1990) and COBYLA (LN_COBYLA,
// Powell 1994).
//
// The local methods are charged the same budget as the global ones: with `restarts` (the
// default) each time one converges by its tolerances (xtol_rel, xtol_abs, ftol_rel; or NLopt's
// ROUNDOFF_LIMITED, which for a local method means it can make no more progress) it starts
// again from a new point drawn uniformly in the box, with maxeval the remaining budget, until
// the Evaluator ends the run. Without, the solver returns when the first local run converges.
// Their tolerances default to xtol_rel 1e-10 and xtol_abs 1e-12 of each side of the box (a
// local run ends once its steps are that small: near a minimum at x = 0 only the absolute one
// can fire), so that a run stuck in a local minimum gives way to the next.
//
// Contract:
// - Every point NLopt asks for goes through the Evaluator, one evaluation each, so NLopt is
//   charged exactly as every other solver. NLopt's maxeval is the remaining budget (the
//   Evaluator's hard cap stays the authority: were NLopt to ask for one point more, the Evaluator
//   refuses it and the run ends as budget_exhausted), stopval is the target and maxtime the time
//   limit, where set.
// - Randomness: NLopt's generator is per thread (thread-local in NLopt 2.7); minimize() seeds it
//   with nlopt::srand right before optimize(), so the same seed gives the same run in any
//   thread. NLopt's Mersenne Twister keeps only 32 bits of its seed, so the 64-bit seed is
//   folded (high ^ low) rather than truncated. The starting point that CRS2, ISRES and ESCH put
//   in their first population is drawn uniformly in the box from gfo::Rng(seed), not the box
//   centre, which would hand them the optimum of every centred test function for free; DIRECT
//   ignores it (it starts at the centre by design).
// - Constraints: ISRES and COBYLA receive the problem's inequality constraints g(x) <= 0 and see
// the raw
//   objective (Evaluator::evaluate_with_constraints computes f and g once per point; the
//   constraint callback reads g cached for that same x, so a point is charged once). The others
//   have no constraint handling: on a constrained problem they minimise the Evaluator's
//   penalised value f + kPenaltyWeight * sum(max(0, g_i)) (evaluator.hpp).
// - Points: NLopt keeps its points in the box; should rounding ever put a coordinate outside
//   (ESCH and DIRECT map from a unit interval), it is clamped to the box before evaluation.
// - Stops: the Evaluator's StopRequested and any exception of the problem are caught inside the
//   callback, NLopt is stopped with force_stop, and the exception is rethrown after optimize(),
//   so gfo::solve records budget, target and time-limit stops and failures with their original
//   message. When NLopt stops by itself the message is its result code ("NLopt: XTOL_REACHED");
//   NLopt's failures (ROUNDOFF_LIMITED, invalid arguments such as a CRS2 population below n + 1,
//   FAILURE) become std::runtime_error naming the solver and the cause.
#pragma once

#include <gfo/solvers/method_family.hpp>
#include <gfo/solvers/nlopt_methods.hpp>
#include <gfo/solvers/solver.hpp>

namespace gfo {

// What the engine runs: a method and the values of its options. A setting the method has no
// option for keeps the value here, which the engine does not read for that method.
struct NloptSettings {
  NloptMethod method = NloptMethod::crs2;
  long long population = 0;  // CRS2, ISRES, ESCH, MLSL only; 0 = NLopt's default
  double xtol_rel = 0.0;
  double ftol_rel = 0.0;
  double xtol_abs = 0.0;                         // local methods and MLSL's local runs only
  double initial_step = 0.0;                     // local methods and MLSL's local runs only
  bool restarts = false;                         // local methods only
  NloptLocal local_method = NloptLocal::bobyqa;  // MLSL only
};

// The engine of every NLopt method.
class NloptSolver : public Solver {
 public:
  using Plan = NloptSettings;

  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override;
  // CRS2 needs a population of at least n + 1; the population's memory is capped.
  std::optional<std::string> precheck(std::size_t dimension) const override;

 protected:
  NloptSolver(std::string id, ParameterMap options, const NloptSettings& settings)
      : Solver(std::move(id), std::move(options)), settings_(settings) {}

 private:
  NloptSettings settings_;
};

struct NloptFamily {
  static constexpr std::string_view name = "nlopt";
  using Engine = NloptSolver;
  using Methods = NloptMethods;

  // The settings of method M: the options of its shape (nlopt_methods.hpp), by name.
  template <typename M>
  static NloptSettings plan(const typename M::Options& options) {
    NloptSettings settings;
    settings.method = M::method;
    settings.xtol_rel = options.xtol_rel;
    settings.ftol_rel = options.ftol_rel;
    if constexpr (requires { options.population; }) settings.population = options.population;
    if constexpr (requires { options.xtol_abs; }) {
      settings.xtol_abs = options.xtol_abs;
      settings.initial_step = options.initial_step;
    }
    if constexpr (requires { options.restarts; }) settings.restarts = options.restarts;
    if constexpr (requires { options.local_method; }) settings.local_method = options.local_method;
    return settings;
  }
};

// The solver of an NLopt method M, as NloptSolverFor<NloptCrs2>(options).
template <typename Method>
using NloptSolverFor = FamilySolver<NloptFamily, Method>;

}  // namespace gfo
