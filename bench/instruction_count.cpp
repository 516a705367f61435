// Instructions executed per evaluation: a cost measure that is the same on every run of one
// binary, whatever the machine's load, counted by valgrind's callgrind.
//
// Run it through the script, which runs it under callgrind and writes the counts as JSON:
//   scripts/instruction-count.sh build --out counts.json
//   scripts/instruction_count.py compare base.json counts.json
// Run by hand:
//   valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file=DIR/callgrind.out
//       build/bench/instruction_count
//
// Each workload is a fixed number of evaluations, bracketed by callgrind client requests: its
// counts are zeroed, collected only while it runs, and dumped under its name (the dump's
// "desc: Trigger: Client Request: NAME" line), so that each dump holds that workload alone.
// Setup (building problems and solvers, drawing points) runs outside the brackets.
// - objective/<id>: N evaluations through gfo::Evaluator, one point at a time, cycling through
//   kPointCount points drawn once, uniform in the box, from a fixed seed (the robot at its best
//   known design): the objective plus the bookkeeping every solver pays for an evaluation.
// - objective/<id>/batch: the same through Evaluator::evaluate_batch, kBatchSize points a call,
//   for the problems with a batch function.
// - solver/<id>/sphere-10: one gfo::solve with default options, seed 1, budget kSolverBudget.
//   Its overhead per evaluation is computed by the script (see run_solver).
//
// Stdout lists the workloads, one line each: "workload NAME KIND EVALUATIONS BASE", for the
// script to pair with the dumps. BASE is what to subtract: "-" for nothing, or terms
// WORKLOAD*EVALUATIONS joined by commas, each that many evaluations at that workload's count
// per evaluation.
//
// Nothing inside a bracket may depend on the clock, the environment or addresses: the
// Evaluator's and solve's clock reads only add to time fields, which no branch reads when no
// time limit is set. The script runs with a fixed environment, LD_BIND_NOW=1 (symbols resolved
// at start-up, not on their first call inside a workload) and address randomisation off.
#include <valgrind/callgrind.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include <gfo/problems/registry.hpp>
#include <gfo/solvers/evaluator.hpp>
#include <gfo/solvers/registry.hpp>
#include <gfo/solvers/solver.hpp>

namespace {

constexpr std::size_t kPointCount = 64;
constexpr std::size_t kBatchSize = 256;
constexpr std::uint64_t kSolverBudget = 20000;
constexpr std::uint64_t kPointSeed = 2009;

constexpr const char* kOverheadProblem = "sphere-10";
constexpr const char* kOverheadSingle = "objective/sphere-10";
constexpr const char* kOverheadBatch = "objective/sphere-10/batch";

struct ObjectiveWorkload {
  const char* problem_id;
  std::uint64_t evaluations;
  bool batch;  // also through evaluate_batch
};

// Budgets chosen so that each workload takes at most a few seconds under callgrind, and
// multiples of 100 so that a build with GFO_EXTRA_OBJECTIVE_EVERY=100 (cmake/gfo_library.cmake)
// does exactly 1 % more objective calls. sphere-10 has as many evaluations as a solve, so that
// the overhead subtracts what was measured, on both of the Evaluator's paths.
constexpr ObjectiveWorkload kObjectiveWorkloads[] = {
    {"sphere-10", kSolverBudget, true}, {"robot-apr20-case1", 1600, false},
    {"rastrigin-10", 20000, false},     {"rosenbrock-10", 20000, false},
    {"bbob-f10-10", 12800, true},       {"bbob-f15-10", 12800, true},
    {"bbob-f21-10", 12800, true},
};

constexpr const char* kSolverIds[] = {"cmaes", "ga", "nlopt-crs2", "mc", "pagmo-de1220"};

// The client requests, around one workload. Outside valgrind they cost a few instructions.
template <typename Work>
void measured(const std::string& name, Work&& work) {
  CALLGRIND_ZERO_STATS;
  CALLGRIND_TOGGLE_COLLECT;
  work();
  CALLGRIND_TOGGLE_COLLECT;
  CALLGRIND_DUMP_STATS_AT(name.c_str());
}

void announce(const std::string& name, const char* kind, std::uint64_t evaluations,
              const char* base) {
  std::printf("workload %s %s %llu %s\n", name.c_str(), kind,
              static_cast<unsigned long long>(evaluations), base);
  std::fflush(stdout);
}

// kPointCount points row by row: the best known point for a problem with one (its cost varies
// little from point to point, and this one is meaningful), uniform in the box otherwise.
std::vector<double> fixed_points(const gfo::Problem& problem) {
  const std::size_t n = problem.dimension();
  std::vector<double> xs(kPointCount * n);
  const bool use_best =
      problem.id.starts_with("robot-") && problem.best_known && problem.best_known->x.size() == n;
  std::mt19937_64 engine(kPointSeed);
  for (std::size_t k = 0; k < kPointCount; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      std::uniform_real_distribution<double> uniform(problem.lower[i], problem.upper[i]);
      xs[k * n + i] = use_best ? problem.best_known->x[i] : uniform(engine);
    }
  return xs;
}

// The Evaluator throws StopRequested once its budget is spent; the budget is one above the
// workload's evaluations so that every evaluation returns normally.
gfo::StopRules rules_for(std::uint64_t evaluations) {
  gfo::StopRules rules;
  rules.budget = evaluations + 1;
  return rules;
}

void run_objective(const ObjectiveWorkload& workload) {
  const gfo::Problem problem = gfo::make_problem(workload.problem_id);
  const std::size_t n = problem.dimension();
  const std::vector<double> xs = fixed_points(problem);
  const std::string name = std::string("objective/") + workload.problem_id;
  {
    gfo::Evaluator evaluator(problem, rules_for(workload.evaluations));
    volatile double sink = 0.0;  // keeps the values, so that no call can be dropped
    measured(name, [&] {
      for (std::uint64_t e = 0; e < workload.evaluations; ++e)
        sink = evaluator(std::span<const double>(xs).subspan((e % kPointCount) * n, n));
    });
    announce(name, "objective", evaluator.evaluations(), "-");
  }
  if (!workload.batch) return;
  std::vector<double> batch(kBatchSize * n);
  for (std::size_t k = 0; k < kBatchSize; ++k)
    std::copy_n(xs.begin() + static_cast<std::ptrdiff_t>((k % kPointCount) * n), n,
                batch.begin() + static_cast<std::ptrdiff_t>(k * n));
  std::vector<double> values(kBatchSize);
  gfo::Evaluator evaluator(problem, rules_for(workload.evaluations));
  measured(name + "/batch", [&] {
    for (std::uint64_t e = 0; e < workload.evaluations; e += kBatchSize) {
      const std::size_t count = std::min<std::uint64_t>(kBatchSize, workload.evaluations - e);
      evaluator.evaluate_batch(std::span<const double>(batch).first(count * n),
                               std::span<double>(values).first(count));
    }
  });
  announce(name + "/batch", "objective", evaluator.evaluations(), "-");
}

// The problem with its batch function counting the points it is given.
gfo::Problem counting_batches(const gfo::Problem& problem, std::uint64_t& batch_points) {
  gfo::Problem copy = problem;
  if (problem.objective_batch)
    copy.objective_batch = [batch = problem.objective_batch, &batch_points](
                               std::span<const double> xs, std::span<double> values) {
      batch_points += values.size();
      batch(xs, values);
    };
  return copy;
}

// A solver's overhead per evaluation is its solve less what its evaluations cost through the
// Evaluator alone, measured in objective/sphere-10 (one point a call) and
// objective/sphere-10/batch, each path for the evaluations the solver made through it. Why
// this is the definition: the solve's instructions are the objective's, the Evaluator's and
// the solver's. The Evaluator's bookkeeping is the same for every solver that takes the same
// path, and is measured with the objective, so what remains is what this solver adds, the
// figure that tells solvers apart. It does not move when only the objective or the Evaluator
// changes (that shows up once, in the objective workloads, not in every solver's overhead).
// sphere-10 is among the cheapest objectives, so little is subtracted beside the Evaluator.
// What the Evaluator does differently for the solver's points is charged to the solver: more
// improvements to record than at the fixed points, and batches of another size than
// kBatchSize (each batch reads the clock twice, whatever its size).
//
// Which path a solver takes is learnt from an identical solve, uncounted, on a copy of the
// problem whose batch function counts the points it is given: the same seed gives the same
// run, and the solve that is counted runs on the problem itself, with nothing added. The
// points evaluated one at a time are the evaluations less those given to the batch function,
// so that a build whose Evaluator calls the objective once more now and then
// (GFO_EXTRA_OBJECTIVE_EVERY) splits them alike.
//
// Returns false when a run failed: its count would measure the failure, not the solver.
bool run_solver(const gfo::Problem& problem, const char* solver_id) {
  const auto solver = gfo::make_solver(solver_id);
  gfo::RunOptions options;
  options.budget = kSolverBudget;
  options.seed = 1;
  std::uint64_t batch_points = 0;
  const gfo::RunResult probe =
      gfo::solve(counting_batches(problem, batch_points), *solver, options);
  gfo::RunResult result;
  const std::string name = std::string("solver/") + solver_id + "/" + problem.id;
  measured(name, [&] { result = gfo::solve(problem, *solver, options); });
  for (const gfo::RunResult* run : {&probe, static_cast<const gfo::RunResult*>(&result)})
    if (run->termination == gfo::Termination::failed || run->evaluations == 0) {
      std::fprintf(stderr, "instruction_count: %s failed: %s\n", name.c_str(),
                   run->message.c_str());
      return false;
    }
  if (probe.evaluations != result.evaluations || batch_points > result.evaluations) {
    std::fprintf(stderr,
                 "instruction_count: %s made %llu evaluations, and %llu on a counting copy of "
                 "the problem (%llu of them in batches); the same seed must give the same run\n",
                 name.c_str(), static_cast<unsigned long long>(result.evaluations),
                 static_cast<unsigned long long>(probe.evaluations),
                 static_cast<unsigned long long>(batch_points));
    return false;
  }
  const std::string base = std::string(kOverheadSingle) + "*" +
                           std::to_string(result.evaluations - batch_points) + "," +
                           kOverheadBatch + "*" + std::to_string(batch_points);
  announce(name, "solver_overhead", result.evaluations, base.c_str());
  return true;
}

}  // namespace

int main() {
  if (!RUNNING_ON_VALGRIND)
    std::fprintf(stderr,
                 "instruction_count: not running under valgrind; the workloads run, but only "
                 "callgrind counts their instructions (scripts/instruction-count.sh)\n");
  try {
    for (const ObjectiveWorkload& workload : kObjectiveWorkloads)
      run_objective(workload);
    const gfo::Problem sphere = gfo::make_problem(kOverheadProblem);
    bool all_ran = true;
    for (const char* solver_id : kSolverIds)
      all_ran = run_solver(sphere, solver_id) && all_ran;
    return all_ran ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "instruction_count: %s\n", error.what());
    return 1;
  }
}
