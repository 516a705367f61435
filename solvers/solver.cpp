#include <gfo/solvers/solver.hpp>

#include <time.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>

#include <gfo/common/format.hpp>
#include <gfo/common/settings.hpp>

namespace gfo {

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Termination from_stop(StopReason reason) {
  switch (reason) {
    case StopReason::budget_exhausted:
      return Termination::budget_exhausted;
    case StopReason::target_reached:
      return Termination::target_reached;
    case StopReason::time_limit:
      return Termination::time_limit;
  }
  return Termination::failed;
}

constexpr EnumName<Termination> kTerminationNames[] = {
    {Termination::not_run, "not_run"},
    {Termination::budget_exhausted, "budget_exhausted"},
    {Termination::target_reached, "target_reached"},
    {Termination::time_limit, "time_limit"},
    {Termination::converged, "converged"},
    {Termination::failed, "failed"},
};

}  // namespace

std::string_view to_string(Termination termination) {
  const std::string_view name = name_of<Termination>(kTerminationNames, termination);
  return name.empty() ? "unknown" : name;
}

Termination termination_from_string(std::string_view name) {
  if (const auto termination = value_of<Termination>(kTerminationNames, name)) return *termination;
  throw std::invalid_argument("unknown termination '" + std::string(name) + "'");
}

std::optional<std::string> memory_precheck(std::string_view solver, std::string_view field,
                                           std::string_view value, double bytes) {
  if (bytes <= kMaxSolverMemoryBytes) return std::nullopt;
  char needed[64];
  std::snprintf(needed, sizeof needed, "%.3g GiB", bytes / 1073741824.0);
  return std::string(solver) + ": " + std::string(field) + " is " + std::string(value) +
         "; it would need about " + needed + " of memory, above the limit of 4 GiB";
}

void check_run_options(const RunOptions& options) {
  const auto refuse = [](const char* setting, const std::string& value, const char* expected) {
    throw std::invalid_argument(std::string(setting) + " is " + value + "; expected " + expected);
  };
  const auto whole = [&](const WholeSetting& rule, std::uint64_t value) {
    if (value > static_cast<std::uint64_t>(INT64_MAX) ||
        !allowed(rule, static_cast<std::int64_t>(value)))
      refuse(rule.name, std::to_string(value), rule.expected);
  };
  whole(kBudgetSetting, options.budget);  // any seed is one: trials' seeds use all 64 bits
  whole(kRecordPointsSetting, options.record_points);
  if (options.target && !allowed(kTargetSetting, *options.target))
    refuse("target", format_real(*options.target), kTargetSetting.expected);
  if (options.max_wall_seconds && !allowed(kMaxWallSecondsSetting, *options.max_wall_seconds))
    refuse(kMaxWallSecondsSetting.name, format_real(*options.max_wall_seconds),
           kMaxWallSecondsSetting.expected);
}

RunResult solve(const Problem& problem, const Solver& solver, const RunOptions& options) {
  check_run_options(options);
  RunResult result;
  result.problem = problem.id;
  result.solver_id = solver.id();
  result.seed = options.seed;
  result.budget = options.budget;

  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  Evaluator evaluator(problem, StopRules{options.budget, options.target, options.max_wall_seconds,
                                         options.record_points});
  evaluator.set_state_sink(options.state_sink);
  try {
    // What the method cannot hold at this dimension (solve's callers, the CLI, Python and the
    // studio, all come through here) fails the trial before anything is allocated, rather
    // than ending it in a std::bad_alloc or, inside a library, a crash.
    if (auto refused = solver.precheck(problem.dimension())) throw std::runtime_error(*refused);
    result.message = solver.minimize(evaluator, options.seed);
    // The solver returned by itself; it may have done so on reaching a rule the evaluator
    // enforces too (NLopt's maxeval and stopval), which then names the termination.
    if (evaluator.stop_reason()) {
      result.termination = from_stop(*evaluator.stop_reason());
    } else if (evaluator.evaluations() >= options.budget) {
      result.termination = Termination::budget_exhausted;
    } else if (options.target && evaluator.best_f() <= *options.target) {
      result.termination = Termination::target_reached;
    } else {
      result.termination = Termination::converged;
    }
  } catch (const StopRequested& stop) {
    result.termination = from_stop(stop.reason);
    result.message.clear();
  } catch (const std::bad_alloc&) {
    result.termination = Termination::failed;
    result.message = "out of memory: the solver's working set at dimension " +
                     std::to_string(problem.dimension()) +
                     " did not fit in this machine's memory (std::bad_alloc)";
  } catch (const std::exception& error) {
    result.termination = Termination::failed;
    result.message = error.what();
  } catch (...) {
    result.termination = Termination::failed;
    result.message = "unknown exception";
  }
  if (result.termination != Termination::converged && result.termination != Termination::failed &&
      result.message.empty())
    result.message = std::string(to_string(result.termination));

  result.cpu_seconds = thread_cpu_seconds() - cpu_start;
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.evaluations = evaluator.evaluations();
  result.best_f = evaluator.best_f();
  result.best_x = evaluator.best_x();
  result.trace = evaluator.trace();
  result.objective_seconds = evaluator.objective_seconds();
  result.sampled_points = evaluator.recorded_points();
  return result;
}

std::string brief_report(const RunResult& result) {
  char line[512];
  std::snprintf(
      line, sizeof line, "%s on %s: best %.10g after %llu of %llu evaluations (%s%s%s), %.3g s",
      result.solver_id.c_str(), result.problem.c_str(), result.best_f,
      static_cast<unsigned long long>(result.evaluations),
      static_cast<unsigned long long>(result.budget),
      std::string(to_string(result.termination)).c_str(),
      result.message.empty() || result.message == to_string(result.termination) ? "" : ": ",
      result.message == to_string(result.termination) ? "" : result.message.c_str(),
      result.wall_seconds);
  return line;
}

}  // namespace gfo
