// Cost of one evaluation of every listed problem, and the APR 20 robot model against its naive
// transcription.
//
// Run:
//   build/bench/benchmarks/problem_benchmark                           # everything
//   build/bench/benchmarks/problem_benchmark --benchmark_filter=robot  # the robot comparison
//   build/bench/benchmarks/problem_benchmark --benchmark_filter=evaluate/sphere
//
// Benchmarks:
// - evaluate/<id>: one evaluation (objective, plus the constraints of a constrained problem, as
//   the Evaluator makes them) of each id of gfo::listed_problem_ids(), registered at run time,
//   at a fixed point inside the box (coordinate i at fraction 0.3 + 0.4 i / n of its interval:
//   away from the centre and the corners, where test functions have special values).
// - robot/reference/caseN and robot/production/caseN: gfo::reference::robot_apr20_average_force
//   and RobotApr20Model::average_force at the Table 2 design of case N on the paper's 19 x 19 =
//   361-point grid.
// - robot/speedup/caseN: both in the same loop, timed separately; counters reference_us,
//   production_us and speedup (reference time / production time).
// Before timing, each robot benchmark checks once that the two agree to 1e-12 relative and
// skips with an error otherwise.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bench/robot_apr20_reference.hpp"
#include "problems/registry.hpp"
#include "problems/robot_apr20.hpp"

namespace {

constexpr double kAgreement = 1e-12;  // relative, between reference and production
constexpr std::size_t kPaperGridPoints = 361;

std::vector<double> fixed_point(const gfo::Problem& problem) {
  const std::size_t n = problem.dimension();
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double fraction = 0.3 + 0.4 * static_cast<double>(i) / static_cast<double>(n);
    x[i] = problem.lower[i] + fraction * (problem.upper[i] - problem.lower[i]);
  }
  return x;
}

void register_problem(const std::string& id) {
  auto problem = std::make_shared<const gfo::Problem>(gfo::make_problem(id));
  benchmark::RegisterBenchmark(("evaluate/" + id).c_str(), [problem](benchmark::State& state) {
    const std::vector<double> x = fixed_point(*problem);
    std::vector<double> g(problem->num_constraints);
    for (auto _ : state) {
      double f = problem->objective(x);
      benchmark::DoNotOptimize(f);
      if (problem->is_constrained()) {
        problem->constraints(x, g);
        benchmark::DoNotOptimize(g.data());
      }
      benchmark::ClobberMemory();
    }
    state.counters["dimension"] = static_cast<double>(problem->dimension());
  });
}

// The model, design and config of one case, checked once: the grid is the paper's and the two
// implementations agree. Returns false (after SkipWithError) otherwise.
struct RobotCase {
  gfo::RobotApr20Config config;
  std::vector<double> design;
  std::unique_ptr<gfo::RobotApr20Model> model;

  bool prepare(int case_number, benchmark::State& state) {
    config = gfo::robot_apr20_case_config(case_number);
    design = gfo::robot_apr20_table2_design(case_number);
    model = std::make_unique<gfo::RobotApr20Model>(config);
    if (model->grid_points() != kPaperGridPoints) {
      state.SkipWithError(
          ("grid has " + std::to_string(model->grid_points()) + " points; expected the paper's 361")
              .c_str());
      return false;
    }
    const double reference = gfo::reference::robot_apr20_average_force(config, design);
    const double production = model->average_force(design);
    const double relative = std::abs(production - reference) / std::abs(reference);
    if (!std::isfinite(reference) || !(relative <= kAgreement)) {
      state.SkipWithError(("reference fav " + std::to_string(reference) + " and production fav " +
                           std::to_string(production) + " differ by " + std::to_string(relative) +
                           " relative; expected at most 1e-12")
                              .c_str());
      return false;
    }
    return true;
  }
};

void robot_reference(benchmark::State& state, int case_number) {
  RobotCase robot;
  if (!robot.prepare(case_number, state)) return;
  for (auto _ : state) {
    double f = gfo::reference::robot_apr20_average_force(robot.config, robot.design);
    benchmark::DoNotOptimize(f);
  }
}

void robot_production(benchmark::State& state, int case_number) {
  RobotCase robot;
  if (!robot.prepare(case_number, state)) return;
  for (auto _ : state) {
    double f = robot.model->average_force(robot.design);
    benchmark::DoNotOptimize(f);
  }
}

// Both in one loop, so the ratio comes from one run under the same machine load. Production
// calls go in groups so that its time is well above the clock's resolution and cost.
void robot_speedup(benchmark::State& state, int case_number) {
  using Clock = std::chrono::steady_clock;
  constexpr int kProductionCalls = 16;
  RobotCase robot;
  if (!robot.prepare(case_number, state)) return;
  Clock::duration reference_time{}, production_time{};
  for (auto _ : state) {
    const auto t0 = Clock::now();
    double f = gfo::reference::robot_apr20_average_force(robot.config, robot.design);
    benchmark::DoNotOptimize(f);
    const auto t1 = Clock::now();
    for (int i = 0; i < kProductionCalls; ++i) {
      double g = robot.model->average_force(robot.design);
      benchmark::DoNotOptimize(g);
    }
    const auto t2 = Clock::now();
    reference_time += t1 - t0;
    production_time += t2 - t1;
  }
  const double iterations = static_cast<double>(state.iterations());
  const double reference_us =
      std::chrono::duration<double, std::micro>(reference_time).count() / iterations;
  const double production_us = std::chrono::duration<double, std::micro>(production_time).count() /
                               (iterations * kProductionCalls);
  state.counters["reference_us"] = reference_us;
  state.counters["production_us"] = production_us;
  state.counters["speedup"] = reference_us / production_us;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (const std::string& id : gfo::listed_problem_ids())
    register_problem(id);
  for (int case_number = 1; case_number <= 4; ++case_number) {
    const std::string suffix = "/case" + std::to_string(case_number);
    benchmark::RegisterBenchmark(("robot/reference" + suffix).c_str(), robot_reference,
                                 case_number);
    benchmark::RegisterBenchmark(("robot/production" + suffix).c_str(), robot_production,
                                 case_number);
    benchmark::RegisterBenchmark(("robot/speedup" + suffix).c_str(), robot_speedup, case_number);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
