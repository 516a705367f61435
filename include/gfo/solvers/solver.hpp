// The solver interface and the one function that runs a solver on a problem.
//
// A solver is built from its options (registry.hpp) and is then immutable: minimize() is const
// and keeps its state on the stack, so one solver object may run in many threads at once. It
// owns no randomness beyond the seed it is handed, so the same seed gives the same run.
//
// gfo::solve() gives the solver an Evaluator (evaluator.hpp), which counts, enforces the
// budget, target and time limit, and keeps the best point and trace; the solver reports nothing
// but why it stopped when it stops by itself. Whatever the solver or objective throws becomes a
// result with termination `failed` and the exception's message.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <gfo/common/parameters.hpp>
#include <gfo/problems/problem.hpp>
#include <gfo/solvers/evaluator.hpp>
#include <gfo/solvers/options.hpp>

namespace gfo {

enum class Termination {
  not_run,           // the state of a default-constructed result
  budget_exhausted,  // every evaluation of the budget was used
  target_reached,    // best_f <= target
  time_limit,        // max_wall_seconds passed
  converged,         // the solver stopped by itself (see message)
  failed,            // the objective or the solver threw (see message)
};

std::string_view to_string(Termination termination);
// Throws std::invalid_argument for an unknown name.
Termination termination_from_string(std::string_view name);

struct RunOptions {
  std::uint64_t budget = 10000;            // evaluations, a hard cap
  std::optional<double> target;            // stop when best_f <= target
  std::optional<double> max_wall_seconds;  // stop after this much wall time
  std::uint64_t seed = 1;
  std::size_t record_points = 0;  // keep the first this many evaluated points (for plots)
  // Receives the solver's own state as it runs (solver_state.hpp); empty in campaigns.
  SolverStateSink state_sink;
};

struct RunResult {
  std::string problem;
  std::string solver_id;  // its registry id (RunResult JSON: "solver")
  std::uint64_t seed = 0;
  std::uint64_t budget = 0;
  std::uint64_t evaluations = 0;
  std::vector<double> best_x;  // empty when no feasible finite point was found
  double best_f = std::numeric_limits<double>::infinity();
  Termination termination = Termination::not_run;
  std::string message = "solve was not called";
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;        // CPU time of the thread that ran the trial
  double objective_seconds = 0.0;  // wall time spent inside the objective
  std::vector<TracePoint> trace;
  std::vector<std::vector<double>> sampled_points;  // the first RunOptions::record_points
};

// A solver's name in the registry (registry.hpp): its id, by which results, messages and
// campaign files know it, its family and its line in `gfobench list solvers`. Each of gfobench's
// solvers declares its own, the one place its id is written: a static `kLabel` of its class, or
// for a method of a family (method_family.hpp) the method's id and summary and the family's name.
struct SolverLabel {
  std::string_view id;
  std::string_view family;
  std::string_view summary;
};

class Solver {
 public:
  virtual ~Solver() = default;

  const std::string& id() const { return id_; }
  // Every option with the value in force, defaults included (see options.hpp).
  const ParameterMap& options() const { return options_; }

  // Minimises through `evaluator`. Returns when the method stops by itself, with a message
  // saying why; evaluator's StopRequested ends it otherwise and must be let through.
  virtual std::string minimize(Evaluator& evaluator, std::uint64_t seed) const = 0;

  // Why this solver cannot run on a problem of `dimension` variables, found without running it
  // (an option the method refuses at that dimension, a working set above
  // kMaxSolverMemoryBytes); nullopt when nothing is known to stop it. Campaigns ask it of every
  // (problem, solver) pair before the first trial.
  virtual std::optional<std::string> precheck(std::size_t dimension) const {
    (void)dimension;
    return std::nullopt;
  }

 protected:
  Solver(std::string id, ParameterMap options) : id_(std::move(id)), options_(std::move(options)) {}

 private:
  std::string id_;
  ParameterMap options_;
};

// The largest working set a precheck lets a solver allocate: 4 GiB.
inline constexpr double kMaxSolverMemoryBytes = 4294967296.0;

// precheck's refusal of a working set of `bytes` set by option `field` = `value`, naming the
// memory it would need; nullopt within kMaxSolverMemoryBytes.
std::optional<std::string> memory_precheck(std::string_view solver, std::string_view field,
                                           std::string_view value, double bytes);

// Throws std::invalid_argument "<setting> is <value>; expected <what>" unless `options` obey the
// rules of gfo/common/settings.hpp, which campaign files and the command line read by: a
// budget > 0 and at most 2^63 - 1, a finite target, a time limit > 0 and at most
// kMaxRecordPoints recorded points (every 64-bit seed is a seed).
void check_run_options(const RunOptions& options);

// Runs one trial, after check_run_options (whose refusal it throws: the settings, not the
// trial, are wrong). Never throws for a failing objective or solver: see RunResult::termination.
// A solver whose precheck refuses the problem's dimension fails the trial with that refusal,
// before anything is allocated or evaluated; std::bad_alloc during the run fails it as "out of
// memory".
RunResult solve(const Problem& problem, const Solver& solver, const RunOptions& options);

// One line: "ga on branin: best 0.397887 after 1000 evaluations (budget exhausted), 0.01 s".
std::string brief_report(const RunResult& result);

}  // namespace gfo
