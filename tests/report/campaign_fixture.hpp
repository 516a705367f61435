// Small campaigns built in the tests of compare, report and history: cheap 2-D problems, a
// uniform sampler whose budget share and per-evaluation busy wait can be set (to plant quality
// and time regressions), and result sets filled by gfo::solve the way `gfobench run` fills them.
#pragma once

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gfo/campaign/results.hpp>
#include <gfo/campaign/statistics.hpp>
#include <gfo/common/parameters.hpp>
#include <gfo/solvers/random.hpp>
#include <gfo/solvers/solver.hpp>

namespace gfo::report::testing {

// Sphere on [-5, 5]^2 (minimum 0 at the origin), with `work` redundant passes of its sum so that
// one evaluation takes long enough (about a microsecond) for timings to mean something.
inline Problem sphere_2d(int work = 200) {
  Problem p;
  p.id = "test-sphere-2";
  p.description = "sphere, 2-D";
  p.variables = plain_variables(2);
  p.lower = {-5.0, -5.0};
  p.upper = {5.0, 5.0};
  p.best_known = BestKnown{0.0, {0.0, 0.0}, "analytic"};
  p.objective = [work](std::span<const double> x) {
    volatile double sum = 0.0;
    for (int k = 0; k < work; ++k)
      sum = x[0] * x[0] + x[1] * x[1] + 0.0 * sum;
    return static_cast<double>(sum);
  };
  return p;
}

// Rastrigin on [-5.12, 5.12]^2: 20 + sum x_i^2 - 10 cos(2 pi x_i), minimum 0 at the origin.
inline Problem rastrigin_2d() {
  Problem p;
  p.id = "test-rastrigin-2";
  p.description = "Rastrigin, 2-D";
  p.variables = plain_variables(2);
  p.lower = {-5.12, -5.12};
  p.upper = {5.12, 5.12};
  p.best_known = BestKnown{0.0, {0.0, 0.0}, "analytic"};
  p.objective = [](std::span<const double> x) {
    double f = 20.0;
    for (double v : x)
      f += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
    return f;
  };
  return p;
}

// Uniform random sampling that stops after budget_share of the budget and busy-waits spin_us
// microseconds before each evaluation.
class UniformSampler final : public Solver {
 public:
  UniformSampler(double budget_share = 1.0, double spin_us = 0.0)
      : Solver("uniform-test",
               {{"budget_share", format_real(budget_share)}, {"spin_us", format_real(spin_us)}}),
        budget_share_(budget_share),
        spin_us_(spin_us) {}

  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override {
    Rng rng(seed);
    const auto limit = static_cast<std::uint64_t>(
        std::ceil(budget_share_ * static_cast<double>(evaluator.budget())));
    std::vector<double> x(evaluator.dimension());
    while (evaluator.evaluations() < limit) {
      for (std::size_t j = 0; j < x.size(); ++j)
        x[j] = rng.uniform(evaluator.lower()[j], evaluator.upper()[j]);
      if (spin_us_ > 0.0) {
        const auto until =
            std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(spin_us_);
        while (std::chrono::steady_clock::now() < until) {
        }
      }
      evaluator(x);
    }
    return "used its budget share";
  }

 private:
  double budget_share_;
  double spin_us_;
};

struct SolverSetup {
  std::string label;
  double budget_share = 1.0;
  double spin_us = 0.0;
};

struct CampaignSetup {
  std::vector<Problem> problems;
  std::vector<SolverSetup> solvers;
  std::vector<std::vector<double>> targets;  // per problem, descending
  std::uint64_t budget = 1000;
  std::uint64_t repetitions = 8;
  std::uint64_t seed = 1;
  std::size_t record_points = 0;
  std::string date = "2026-12-14T06:00:00Z";
  std::string commit = "unknown";
};

inline campaign::ResultSet empty_result_set(const CampaignSetup& setup) {
  campaign::ResultSet set;
  set.machine = {{"gfobench_commit", setup.commit}, {"date", setup.date}, {"cores", 2}};
  auto& spec = set.campaign;
  spec.name = "report-test";
  spec.seed = setup.seed;
  spec.budget = setup.budget;
  spec.record_points = setup.record_points;
  for (std::uint64_t r = 1; r <= setup.repetitions; ++r)
    spec.repetitions.push_back(r);
  for (std::size_t i = 0; i < setup.problems.size(); ++i) {
    spec.problems.push_back(setup.problems[i].id);
    spec.targets[setup.problems[i].id] = setup.targets.at(i);
  }
  for (const auto& s : setup.solvers)
    spec.solvers.push_back(
        {s.label, "uniform-test", UniformSampler(s.budget_share, s.spin_us).options()});
  return set;
}

inline campaign::Trial run_trial(const CampaignSetup& setup, std::size_t problem_index,
                                 std::size_t solver_index, std::uint64_t repetition) {
  const Problem& problem = setup.problems[problem_index];
  const SolverSetup& s = setup.solvers[solver_index];
  const UniformSampler solver(s.budget_share, s.spin_us);
  RunOptions options;
  options.budget = setup.budget;
  options.seed = campaign::trial_seed(setup.seed, problem.id, s.label, repetition);
  options.record_points = setup.record_points;
  campaign::Trial trial;
  trial.run = solve(problem, solver, options);
  trial.label = s.label;
  trial.solver_id = solver.id();
  trial.repetition = repetition;
  for (double target : setup.targets[problem_index]) {
    trial.evaluations_to_target.push_back(
        {target, campaign::evaluations_to_reach(trial.run.trace, target)});
  }
  return trial;
}

// One conditions block (index 0) with a fixed calibration, for result sets whose trials were
// measured alike by construction: run interleaved in one process, or made up.
inline campaign::Conditions steady_conditions() {
  campaign::ConditionsBlock block;
  block.end_seconds = 1.0;
  block.load_average = block.other_cpu = block.steal = 0.0;
  block.runnable = 3.0;
  block.calibration_start = block.calibration_end = block.calibration = {0.01, 0.01};
  return {{block}};
}

// `set` given steady_conditions, every trial in its block.
inline void measured_alike(campaign::ResultSet& set) {
  set.conditions = steady_conditions();
  for (auto& trial : set.trials)
    trial.block = 0;
}

// Runs the campaigns trial by trial in turn (ABBA order: each set goes first as often as last),
// so that a drift of the machine's speed during the test falls on every set alike: their
// conditions are the same by construction (measured_alike).
inline std::vector<campaign::ResultSet> run_interleaved(const std::vector<CampaignSetup>& setups) {
  std::vector<campaign::ResultSet> sets;
  for (const auto& setup : setups)
    sets.push_back(empty_result_set(setup));
  const CampaignSetup& first = setups.front();
  std::size_t turn = 0;
  for (std::size_t p = 0; p < first.problems.size(); ++p)
    for (std::size_t s = 0; s < first.solvers.size(); ++s)
      for (std::uint64_t r = 1; r <= first.repetitions; ++r, ++turn)
        for (std::size_t k = 0; k < setups.size(); ++k) {
          const std::size_t which = turn % 2 == 0 ? k : setups.size() - 1 - k;
          sets[which].trials.push_back(run_trial(setups[which], p, s, r));
        }
  for (auto& set : sets)
    measured_alike(set);
  return sets;
}

inline campaign::ResultSet run_campaign(const CampaignSetup& setup) {
  return run_interleaved({setup}).front();
}

}  // namespace gfo::report::testing
