// NLopt's derivative-free methods behind gfo::Solver. Global: CRS2 with local mutation
// (GN_CRS2_LM), ISRES (GN_ISRES), DIRECT (GN_DIRECT), DIRECT-L (GN_DIRECT_L), ESCH (GN_ESCH) and
// MLSL with low-discrepancy (Sobol) starts (G_MLSL_LDS, Kan and Timmer 1987) around a local
// method chosen by option `local_method`. Local: BOBYQA (LN_BOBYQA, Powell 2009), Nelder-Mead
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

#include <gfo/solvers/solver.hpp>

namespace gfo {

enum class NloptMethod {
  crs2,
  isres,
  direct,
  direct_l,
  esch,
  bobyqa,
  neldermead,
  sbplx,
  cobyla,
  mlsl_lds
};

// The solver id of each method.
inline constexpr EnumName<NloptMethod> kNloptSolverIds[] = {
    {NloptMethod::crs2, "nlopt-crs2"},
    {NloptMethod::isres, "nlopt-isres"},
    {NloptMethod::direct, "nlopt-direct"},
    {NloptMethod::direct_l, "nlopt-direct-l"},
    {NloptMethod::esch, "nlopt-esch"},
    {NloptMethod::bobyqa, "nlopt-bobyqa"},
    {NloptMethod::neldermead, "nlopt-neldermead"},
    {NloptMethod::sbplx, "nlopt-sbplx"},
    {NloptMethod::cobyla, "nlopt-cobyla"},
    {NloptMethod::mlsl_lds, "nlopt-mlsl-lds"},
};

// "nlopt-crs2", "nlopt-isres", ..., "nlopt-mlsl-lds".
std::string_view nlopt_solver_id(NloptMethod method);

// The local methods MLSL can run (option local_method).
enum class NloptLocal { bobyqa, neldermead, sbplx, cobyla };
inline constexpr EnumName<NloptLocal> kNloptLocals[] = {{NloptLocal::bobyqa, "bobyqa"},
                                                        {NloptLocal::neldermead, "neldermead"},
                                                        {NloptLocal::sbplx, "sbplx"},
                                                        {NloptLocal::cobyla, "cobyla"}};

struct NloptOptions {
  explicit NloptOptions(NloptMethod method_ = NloptMethod::crs2) : method(method_) {
    if (is_local() || method == NloptMethod::mlsl_lds) {
      xtol_rel = 1e-10;
      xtol_abs = 1e-12;
    }
  }

  NloptMethod method;        // not an option: fixed by the solver id
  long long population = 0;  // CRS2, ISRES, ESCH, MLSL only; 0 = NLopt's default
  double xtol_rel = 0.0;     // NLopt's relative x tolerance; 0 = off, the budget decides
  double ftol_rel = 0.0;     // NLopt's relative f tolerance; 0 = off, the budget decides
  // Local methods and MLSL's local runs only:
  double xtol_abs = 0.0;      // absolute x tolerance, a fraction of each side of the box; 0 = off
  double initial_step = 0.0;  // first step, a fraction of each side of the box; 0 = NLopt's
  bool restarts = true;       // local methods: restart from a uniform point when converged
  NloptLocal local_method = NloptLocal::bobyqa;  // MLSL only

  static constexpr long long kMaxPopulation = 100000000;

  bool has_population() const {
    return method == NloptMethod::crs2 || method == NloptMethod::isres ||
           method == NloptMethod::esch || method == NloptMethod::mlsl_lds;
  }
  bool is_local() const {
    return method == NloptMethod::bobyqa || method == NloptMethod::neldermead ||
           method == NloptMethod::sbplx || method == NloptMethod::cobyla;
  }
  // ISRES and COBYLA take the constraints themselves.
  bool handles_constraints() const {
    return method == NloptMethod::isres || method == NloptMethod::cobyla;
  }
  // The options of `method`: population only where the method has one.
  static const OptionTable<NloptOptions>& table(NloptMethod method);
  bool operator==(const NloptOptions&) const = default;
};

class NloptSolver : public Solver {
 public:
  explicit NloptSolver(const NloptOptions& options);
  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override;
  // CRS2 needs a population of at least n + 1; the population's memory is capped.
  std::optional<std::string> precheck(std::size_t dimension) const override;

 private:
  NloptOptions options_;
};

// One type per method, so that the registry builds each from its own Options.
template <NloptMethod kMethod>
class NloptSolverFor final : public NloptSolver {
 public:
  struct Options : NloptOptions {
    Options() : NloptOptions(kMethod) {}
    static const OptionTable<NloptOptions>& table() { return NloptOptions::table(kMethod); }
  };
  explicit NloptSolverFor(const Options& options = {}) : NloptSolver(options) {}
};

using NloptCrs2 = NloptSolverFor<NloptMethod::crs2>;
using NloptIsres = NloptSolverFor<NloptMethod::isres>;
using NloptDirect = NloptSolverFor<NloptMethod::direct>;
using NloptDirectL = NloptSolverFor<NloptMethod::direct_l>;
using NloptEsch = NloptSolverFor<NloptMethod::esch>;
using NloptBobyqa = NloptSolverFor<NloptMethod::bobyqa>;
using NloptNelderMead = NloptSolverFor<NloptMethod::neldermead>;
using NloptSbplx = NloptSolverFor<NloptMethod::sbplx>;
using NloptCobyla = NloptSolverFor<NloptMethod::cobyla>;
using NloptMlslLds = NloptSolverFor<NloptMethod::mlsl_lds>;

}  // namespace gfo
