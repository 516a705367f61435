#include <gfo/solvers/nlopt_solver.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <exception>
#include <nlopt.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include <gfo/solvers/random.hpp>

namespace gfo {

namespace {

// What a callback returns once the run is being stopped: NLopt discards it after force_stop.
constexpr double kHarmless = HUGE_VAL;

bool has_population(NloptMethod method) {
  return method == NloptMethod::crs2 || method == NloptMethod::isres ||
         method == NloptMethod::esch || method == NloptMethod::mlsl_lds;
}

bool is_local(NloptMethod method) {
  return method == NloptMethod::bobyqa || method == NloptMethod::neldermead ||
         method == NloptMethod::sbplx || method == NloptMethod::cobyla;
}

// ISRES and COBYLA take the constraints themselves.
bool handles_constraints(NloptMethod method) {
  return method == NloptMethod::isres || method == NloptMethod::cobyla;
}

nlopt::algorithm algorithm_of(NloptMethod method) {
  switch (method) {
    case NloptMethod::crs2:
      return nlopt::GN_CRS2_LM;
    case NloptMethod::isres:
      return nlopt::GN_ISRES;
    case NloptMethod::direct:
      return nlopt::GN_DIRECT;
    case NloptMethod::direct_l:
      return nlopt::GN_DIRECT_L;
    case NloptMethod::esch:
      return nlopt::GN_ESCH;
    case NloptMethod::bobyqa:
      return nlopt::LN_BOBYQA;
    case NloptMethod::neldermead:
      return nlopt::LN_NELDERMEAD;
    case NloptMethod::sbplx:
      return nlopt::LN_SBPLX;
    case NloptMethod::cobyla:
      return nlopt::LN_COBYLA;
    case NloptMethod::mlsl_lds:
      return nlopt::G_MLSL_LDS;
  }
  throw std::logic_error("unknown NloptMethod");
}

nlopt::algorithm algorithm_of(NloptLocal method) {
  switch (method) {
    case NloptLocal::bobyqa:
      return nlopt::LN_BOBYQA;
    case NloptLocal::neldermead:
      return nlopt::LN_NELDERMEAD;
    case NloptLocal::sbplx:
      return nlopt::LN_SBPLX;
    case NloptLocal::cobyla:
      return nlopt::LN_COBYLA;
  }
  throw std::logic_error("unknown NloptLocal");
}

std::string result_name(nlopt::result result) {
  const char* name = nlopt_result_to_string(static_cast<nlopt_result>(result));
  return name ? name : "result " + std::to_string(static_cast<int>(result));
}

// State shared by the callbacks of one optimize() call; lives on minimize()'s stack.
struct Run {
  Evaluator& evaluator;
  nlopt::opt& opt;
  bool with_constraints;  // ISRES on a constrained problem: raw f, g through the mconstraint
  std::exception_ptr error;
  std::vector<double> point;  // the point NLopt passed, clamped to the box
  // Local methods: a point with a NaN coordinate (COBYLA's linear models break down on +inf
  // values) ends the local run, which then restarts, rather than the trial.
  bool stop_on_nan = false;
  bool stopped_on_nan = false;

  // The last point evaluated with its constraints; each half is handed out once, so a point
  // NLopt asks for again (and counts again) is charged again.
  std::vector<double> cached_x, cached_g;
  double cached_f = 0.0;
  bool cached_f_unread = false;
  bool cached_g_unread = false;

  Run(Evaluator& evaluator_, nlopt::opt& opt_, bool with_constraints_)
      : evaluator(evaluator_),
        opt(opt_),
        with_constraints(with_constraints_),
        point(evaluator_.dimension()),
        cached_x(evaluator_.dimension()),
        cached_g(evaluator_.num_constraints()) {}

  void clamp(const double* x) {
    const auto lower = evaluator.lower();
    const auto upper = evaluator.upper();
    // A NaN stays NaN, so that the Evaluator refuses it as the solver bug it would be.
    for (std::size_t i = 0; i < point.size(); ++i)
      point[i] = std::clamp(x[i], lower[i], upper[i]);
  }

  // Evaluates point with its constraints unless the cache holds it with the wanted half unread.
  void evaluate_with_constraints(bool for_objective) {
    bool& unread = for_objective ? cached_f_unread : cached_g_unread;
    if (unread && std::equal(point.begin(), point.end(), cached_x.begin())) {
      unread = false;
      return;
    }
    cached_f_unread = cached_g_unread = false;
    cached_x = point;
    cached_f = evaluator.evaluate_with_constraints(point, cached_g);
    cached_f_unread = !for_objective;
    cached_g_unread = for_objective;
  }

  // True (and NLopt stopped) for a NaN point when stop_on_nan is set.
  bool stopped_at_nan(const double* x) {
    if (!stop_on_nan || std::none_of(x, x + point.size(), [](double v) { return std::isnan(v); }))
      return false;
    stopped_on_nan = true;
    opt.force_stop();
    return true;
  }

  void stop_with_current_exception() {
    error = std::current_exception();
    opt.force_stop();
  }
};

double objective(unsigned /*n*/, const double* x, double* /*gradient*/, void* data) {
  Run& run = *static_cast<Run*>(data);
  if (run.error || run.stopped_on_nan) return kHarmless;  // stopping: evaluate nothing more
  if (run.stopped_at_nan(x)) return kHarmless;
  try {
    run.clamp(x);
    if (!run.with_constraints) return run.evaluator(run.point);
    run.evaluate_with_constraints(true);
    return run.cached_f;
  } catch (...) {  // StopRequested or the problem's exception: carried across optimize()
    run.stop_with_current_exception();
    return kHarmless;
  }
}

void constraints(unsigned m, double* g, unsigned /*n*/, const double* x, double* /*gradient*/,
                 void* data) {
  Run& run = *static_cast<Run*>(data);
  std::fill(g, g + m, kHarmless);
  if (run.error || run.stopped_on_nan || run.stopped_at_nan(x)) return;
  try {
    run.clamp(x);
    run.evaluate_with_constraints(false);
    std::copy(run.cached_g.begin(), run.cached_g.end(), g);
  } catch (...) {
    run.stop_with_current_exception();
  }
}

// The doubles NLopt 2.7's local methods allocate at dimension n (their working space, which
// grows as n^2): COBYLA's w of n (3n + 2m + 11) + 4m + 6 with m = 2n + constraints, since NLopt
// turns each finite bound into a constraint (cobyla.c; a few constraints are left out of the
// estimate); BOBYQA's w of (npt + 5)(npt + n) + 3n(n + 5) / 2 with NLopt's npt = 2n + 1
// (bobyqa.c); Nelder-Mead's (n + 1)^2 simplex and 3n more (nldrmd.c). Subplex works in
// subspaces of at most 5 variables: O(n), nothing to refuse.
double local_working_doubles(NloptLocal method, double n) {
  switch (method) {
    case NloptLocal::cobyla: {
      const double m = 2 * n;
      return n * (3 * n + 2 * m + 11) + 4 * m + 6;
    }
    case NloptLocal::bobyqa: {
      const double npt = 2 * n + 1;
      return (npt + 5) * (npt + n) + 3 * n * (n + 5) / 2;
    }
    case NloptLocal::neldermead:
      return (n + 1) * (n + 1) + 3 * n;
    case NloptLocal::sbplx:
      return 0.0;
  }
  return 0.0;
}

std::optional<NloptLocal> local_of(NloptMethod method) {
  switch (method) {
    case NloptMethod::bobyqa:
      return NloptLocal::bobyqa;
    case NloptMethod::neldermead:
      return NloptLocal::neldermead;
    case NloptMethod::sbplx:
      return NloptLocal::sbplx;
    case NloptMethod::cobyla:
      return NloptLocal::cobyla;
    default:
      return std::nullopt;
  }
}

}  // namespace

std::optional<std::string> NloptSolver::precheck(std::size_t dimension) const {
  const std::string& id = Solver::id();
  const double n = static_cast<double>(dimension);
  // A local method's n^2 working space, also inside MLSL. Beyond the 4 GiB cap COBYLA's int
  // arithmetic on its array size overflows (at n = 17500), which crashed the process.
  const auto local = settings_.method == NloptMethod::mlsl_lds
                         ? std::optional<NloptLocal>(settings_.local_method)
                         : local_of(settings_.method);
  const double local_bytes = local ? 8.0 * local_working_doubles(*local, n) : 0.0;
  if (local && !has_population(settings_.method))
    return memory_precheck(id, "the dimension", std::to_string(dimension), local_bytes);
  if (!has_population(settings_.method)) return std::nullopt;  // DIRECT grows with its evaluations
  const long long given = settings_.population;
  // NLopt's crs.c refuses a population below n + 1 (INVALID_ARGS), the simplex it reflects.
  if (settings_.method == NloptMethod::crs2 && given != 0 && static_cast<double>(given) < n + 1)
    return id + ": population is " + std::to_string(given) +
           "; NLopt's CRS2 needs at least dimension + 1 = " + std::to_string(dimension + 1) +
           " (or 0, its default 10(n+1))";
  // The defaults of NLopt 2.7 (crs.c, isres.c, esch.c) and the doubles kept per member: CRS2
  // its point and value in a tree, ISRES points, step sizes and offspring, ESCH parents and
  // 1.5 times as many offspring.
  double population = static_cast<double>(given);
  double per_member = 0.0;
  switch (settings_.method) {
    case NloptMethod::crs2:
      if (given == 0) population = 10 * (n + 1);
      per_member = n + 8;
      break;
    case NloptMethod::isres:
      if (given == 0) population = 20 * (n + 1);
      per_member = 4 * n + 4;
      break;
    case NloptMethod::esch:
      if (given == 0) population = 40;
      per_member = 2.5 * (n + 1);
      break;
    default:
      break;
  }
  if (per_member == 0.0)  // MLSL: its points grow with the evaluations; its local method not
    return memory_precheck(id, "local_method",
                           std::string(name_of<NloptLocal>(kNloptLocals, *local)), local_bytes);
  const std::string value = given == 0 ? "0 (NLopt's default, " + format_real(population) +
                                             " at dimension " + std::to_string(dimension) + ")"
                                       : std::to_string(given);
  return memory_precheck(id, "population", value, population * per_member * 8.0);
}

std::string NloptSolver::minimize(Evaluator& evaluator, std::uint64_t seed) const {
  const std::string& id = Solver::id();
  const std::size_t n = evaluator.dimension();
  const bool with_constraints = handles_constraints(settings_.method) && evaluator.is_constrained();
  const std::vector<double> lower(evaluator.lower().begin(), evaluator.lower().end());
  const std::vector<double> upper(evaluator.upper().begin(), evaluator.upper().end());
  const bool local_runs = is_local(settings_.method) || settings_.method == NloptMethod::mlsl_lds;
  // A fraction of each side of the box, for xtol_abs and initial_step.
  const auto of_box = [&](double fraction) {
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i)
      values[i] = fraction * (upper[i] - lower[i]);
    return values;
  };
  Rng rng(seed);
  for (std::uint64_t restart = 0;; ++restart) {
    nlopt::opt opt(algorithm_of(settings_.method), static_cast<unsigned>(n));
    Run run(evaluator, opt, with_constraints);
    run.stop_on_nan = local_runs;

    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = rng.uniform(lower[i], upper[i]);

    try {
      opt.set_lower_bounds(lower);
      opt.set_upper_bounds(upper);
      opt.set_min_objective(objective, &run);
      if (with_constraints) {
        const std::vector<double> tolerances(evaluator.num_constraints(), 0.0);
        opt.add_inequality_mconstraint(constraints, &run, tolerances);
      }
      // The budget above INT_MAX cannot be told to NLopt; the Evaluator's cap then decides alone.
      opt.set_maxeval(evaluator.remaining() <= static_cast<std::uint64_t>(INT_MAX)
                          ? static_cast<int>(evaluator.remaining())
                          : 0);
      // stopval only where NLopt sees the objective itself: on a penalised value it could stop
      // at an infeasible point that the Evaluator rightly does not count as reaching the target.
      if (evaluator.rules().target && (with_constraints || !evaluator.is_constrained()))
        opt.set_stopval(*evaluator.rules().target);
      if (evaluator.rules().max_wall_seconds) opt.set_maxtime(*evaluator.rules().max_wall_seconds);
      if (has_population(settings_.method))
        opt.set_population(static_cast<unsigned>(settings_.population));
      if (settings_.method == NloptMethod::mlsl_lds) {
        // MLSL runs until the budget; the tolerances are those of its local runs.
        nlopt::opt local(algorithm_of(settings_.local_method), static_cast<unsigned>(n));
        local.set_xtol_rel(settings_.xtol_rel);
        local.set_ftol_rel(settings_.ftol_rel);
        if (settings_.xtol_abs > 0) local.set_xtol_abs(of_box(settings_.xtol_abs));
        if (settings_.initial_step > 0) local.set_initial_step(of_box(settings_.initial_step));
        opt.set_local_optimizer(local);
      } else {
        opt.set_xtol_rel(settings_.xtol_rel);
        opt.set_ftol_rel(settings_.ftol_rel);
        if (local_runs && settings_.xtol_abs > 0) opt.set_xtol_abs(of_box(settings_.xtol_abs));
        if (local_runs && settings_.initial_step > 0)
          opt.set_initial_step(of_box(settings_.initial_step));
      }
    } catch (const std::exception& error) {
      throw std::runtime_error(id + ": NLopt refused the settings: " + error.what());
    }

    double best_f = 0.0;
    nlopt::result result = nlopt::FAILURE;
    // NLopt's engine is thread-local and keeps 32 bits of the seed: fold rather than truncate.
    if (restart == 0)
      nlopt::srand(static_cast<unsigned long>((seed ^ (seed >> 32)) & 0xffffffffULL));
    try {
      result = opt.optimize(x, best_f);
    } catch (const nlopt::roundoff_limited&) {
      if (run.error) std::rethrow_exception(run.error);
      // A local method (or MLSL's local run) that can make no more progress: converged.
      if (!local_runs)
        throw std::runtime_error(id +
                                 ": NLopt stopped on roundoff errors (ROUNDOFF_LIMITED) after " +
                                 std::to_string(evaluator.evaluations()) + " evaluations");
      result = nlopt::ROUNDOFF_LIMITED;
    } catch (const nlopt::forced_stop&) {
      if (run.error) std::rethrow_exception(run.error);
      if (!run.stopped_on_nan)
        throw std::runtime_error(id + ": NLopt was stopped (FORCED_STOP) without a recorded cause");
      result = nlopt::FORCED_STOP;
    } catch (const std::invalid_argument& error) {
      if (run.error) std::rethrow_exception(run.error);
      throw std::runtime_error(id +
                               ": NLopt refused its arguments (INVALID_ARGS): " + error.what());
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& error) {
      if (run.error) std::rethrow_exception(run.error);
      throw std::runtime_error(id + ": NLopt failed (FAILURE): " + error.what());
    }
    if (run.error) std::rethrow_exception(run.error);  // an algorithm that missed force_stop
    // NLopt's maxtime is the Evaluator's time limit, which the run's termination must show.
    if (result == nlopt::MAXTIME_REACHED) throw StopRequested{StopReason::time_limit};
    // MLSL, whose local run gave up on roundoff, starts afresh too (NLopt's engine goes on).
    const bool again =
        evaluator.remaining() > 0 && result != nlopt::MAXEVAL_REACHED &&
        ((is_local(settings_.method) && settings_.restarts) ||
         (settings_.method == NloptMethod::mlsl_lds && result == nlopt::ROUNDOFF_LIMITED));
    if (!again)
      return "NLopt: " + result_name(result) +
             (restart > 0 ? " (after " + std::to_string(restart) + " restarts)" : "");
  }
}

}  // namespace gfo
