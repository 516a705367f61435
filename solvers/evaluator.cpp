#include <gfo/solvers/evaluator.hpp>

#include <gfo/common/parameters.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace gfo {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

Evaluator::Evaluator(const Problem& problem, const StopRules& rules)
    : problem_(problem), rules_(rules), start_(Clock::now()), g_scratch_(problem.num_constraints) {
  if (!problem_.objective)
    throw std::invalid_argument("problem '" + problem_.id + "' has no objective");
  for (std::size_t i = 0; i < kTiledPoints; ++i) {
    tiled_lower_.insert(tiled_lower_.end(), problem.lower.begin(), problem.lower.end());
    tiled_upper_.insert(tiled_upper_.end(), problem.upper.begin(), problem.upper.end());
  }
}

namespace {

// GFO_EXTRA_OBJECTIVE_EVERY (cmake/gfo_library.cmake): a build with a known slowdown, whose
// every N-th evaluation calls the objective twice. Off (0) in every ordinary build.
#ifndef GFO_EXTRA_OBJECTIVE_EVERY
#define GFO_EXTRA_OBJECTIVE_EVERY 0
#endif
constexpr std::uint64_t kExtraObjectiveEvery = GFO_EXTRA_OBJECTIVE_EVERY;

// Whether the evaluation numbered `number` (1-based) calls the objective once more.
constexpr bool repeats_objective(std::uint64_t number) {
  return kExtraObjectiveEvery > 0 && number % kExtraObjectiveEvery == 0;
}

[[maybe_unused]] void discard(double value) {
  volatile double sink = value;  // the repeated call may not be optimised away
  (void)sink;
}

// The error of check_point, out of its way: building the messages would otherwise make the
// check, which runs for every evaluation, save and restore registers every time.
[[noreturn, gnu::cold, gnu::noinline]] void refuse_point(const Problem& problem,
                                                         std::span<const double> x) {
  if (x.size() != problem.dimension())
    throw std::invalid_argument("point of size " + std::to_string(x.size()) +
                                " given to problem '" + problem.id + "'; expected " +
                                std::to_string(problem.dimension()));
  std::size_t i = 0;
  while (x[i] >= problem.lower[i] && x[i] <= problem.upper[i])
    ++i;
  throw std::invalid_argument("coordinate " + std::to_string(i + 1) + " = " + format_real(x[i]) +
                              " is outside the box [" + format_real(problem.lower[i]) + ", " +
                              format_real(problem.upper[i]) + "] of problem '" + problem.id + "'");
}

// Whether lower[i] <= x[i] <= upper[i] for every i < count, without a branch per value.
bool all_inside(const double* x, const double* lower, const double* upper, std::size_t count) {
  int inside = 1;
#pragma omp simd reduction(& : inside)
  for (std::size_t i = 0; i < count; ++i)
    inside &= static_cast<int>(x[i] >= lower[i]) & static_cast<int>(x[i] <= upper[i]);
  return inside != 0;
}

}  // namespace

void check_point(const Problem& problem, std::span<const double> x) {
  if (x.size() != problem.dimension() ||
      !all_inside(x.data(), problem.lower.data(), problem.upper.data(), x.size()))
    refuse_point(problem, x);
}

void Evaluator::check_points(std::span<const double> xs, std::size_t count) const {
  const std::size_t n = dimension(), tile = kTiledPoints * n;
  std::size_t i = 0;
  for (; i + kTiledPoints <= count; i += kTiledPoints)
    if (!all_inside(xs.data() + i * n, tiled_lower_.data(), tiled_upper_.data(), tile))
      break;  // the points one by one find the culprit
  for (; i < count; ++i)
    check_point(problem_, xs.subspan(i * n, n));
}

void Evaluator::check_budget() {
  if (evaluations_ >= rules_.budget) {
    stop_reason_ = StopReason::budget_exhausted;
    throw StopRequested{StopReason::budget_exhausted};
  }
}

double Evaluator::record(std::span<const double> x, double f, std::span<const double> g) {
  ++evaluations_;
  if (recorded_points_.size() < rules_.record_points)
    recorded_points_.emplace_back(x.begin(), x.end());
  double violation = 0.0;
  for (const double gi : g)
    violation += gi > 0.0 ? gi : (std::isnan(gi) ? kInfinity : 0.0);
  if (!std::isfinite(f)) return kInfinity;
  if (violation == 0.0 && f < best_f_) {
    best_f_ = f;
    best_x_.assign(x.begin(), x.end());
    trace_.push_back({evaluations_, f});
    if (rules_.target && f <= *rules_.target) stop_reason_ = StopReason::target_reached;
  }
  return f + kPenaltyWeight * violation;
}

void Evaluator::check_after_evaluation() {
  if (!stop_reason_ && rules_.max_wall_seconds &&
      std::chrono::duration<double>(Clock::now() - start_).count() >= *rules_.max_wall_seconds)
    stop_reason_ = StopReason::time_limit;
  if (stop_reason_) throw StopRequested{*stop_reason_};
}

Evaluator::PointValues Evaluator::evaluate_point(std::span<const double> x, std::span<double> g) {
  check_budget();
  check_point(problem_, x);
  const auto begin = Clock::now();
  double f;
  try {
    f = problem_.objective(x);
    if constexpr (kExtraObjectiveEvery > 0)
      if (repeats_objective(evaluations_ + 1)) discard(problem_.objective(x));
    if (problem_.is_constrained()) problem_.constraints(x, g);
  } catch (...) {
    ++evaluations_;  // a failed evaluation is still spent
    throw;
  }
  objective_seconds_ += std::chrono::duration<double>(Clock::now() - begin).count();
  const double value = record(x, f, g);
  check_after_evaluation();
  return {f, value};
}

double Evaluator::operator()(std::span<const double> x) {
  return evaluate_point(x, g_scratch_).value;
}

void Evaluator::evaluate_batch(std::span<const double> xs, std::span<double> values) {
  const std::size_t n = dimension();
  if (xs.size() != values.size() * n)
    throw std::invalid_argument("batch of " + std::to_string(xs.size()) + " coordinates for " +
                                std::to_string(values.size()) + " values of problem '" +
                                problem_.id + "'; expected " + std::to_string(values.size() * n));
  check_budget();
  const std::size_t count = std::min<std::uint64_t>(values.size(), remaining());
  check_points(xs, count);

  const auto points = xs.first(count * n);
  const auto out = values.first(count);
  const std::size_t m = problem_.num_constraints;
  std::vector<double> g(count * m);
  const auto book = [&](std::size_t i) {
    out[i] = record(points.subspan(i * n, n), out[i], std::span<const double>(g).subspan(i * m, m));
  };
  std::size_t done = 0;  // points whose objective and constraints are known
  const auto begin = Clock::now();
  try {
    if (problem_.objective_batch) problem_.objective_batch(points, out);
    for (; done < count; ++done) {
      if (!problem_.objective_batch) out[done] = problem_.objective(points.subspan(done * n, n));
      if (m > 0)
        problem_.constraints(points.subspan(done * n, n),
                             std::span<double>(g).subspan(done * m, m));
    }
    if constexpr (kExtraObjectiveEvery > 0)
      for (std::size_t i = 0; i < count; ++i)
        if (repeats_objective(evaluations_ + i + 1))
          discard(problem_.objective(points.subspan(i * n, n)));
  } catch (...) {
    // What was evaluated before the failure is kept; the failing point is spent too.
    objective_seconds_ += std::chrono::duration<double>(Clock::now() - begin).count();
    for (std::size_t i = 0; i < done; ++i)
      book(i);
    ++evaluations_;
    throw;
  }
  objective_seconds_ += std::chrono::duration<double>(Clock::now() - begin).count();
  for (std::size_t i = 0; i < count; ++i)
    book(i);
  for (std::size_t i = count; i < values.size(); ++i)
    values[i] = kInfinity;
  if (count < values.size()) stop_reason_ = StopReason::budget_exhausted;
  check_after_evaluation();
}

double Evaluator::evaluate_with_constraints(std::span<const double> x, std::span<double> g) {
  if (g.size() != problem_.num_constraints)
    throw std::invalid_argument("constraint buffer of size " + std::to_string(g.size()) +
                                " for problem '" + problem_.id + "'; expected " +
                                std::to_string(problem_.num_constraints));
  const double f = evaluate_point(x, g).objective;
  return std::isfinite(f) ? f : kInfinity;
}

}  // namespace gfo
