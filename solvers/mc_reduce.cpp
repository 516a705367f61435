#include <gfo/solvers/mc_reduce.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gfo/solvers/random.hpp>

namespace gfo {

namespace {

// Points drawn and evaluated together within a stage: enough to amortise the evaluator's
// per-batch timing, small enough that a large stage needs no large buffer.
constexpr std::size_t kBatchPoints = 256;

}  // namespace

void reduce_interval(double lower, double upper, double centre, double factor, double floor_width,
                     double box_lower, double box_upper, double& new_lower, double& new_upper) {
  const double width = std::max(factor * (upper - lower), floor_width);
  new_lower = std::max(box_lower, centre - 0.5 * width);
  new_upper = std::min(box_upper, centre + 0.5 * width);
}

const OptionTable<McReduceOptions>& McReduceOptions::table() {
  static const OptionTable<McReduceOptions> table = [] {
    OptionTable<McReduceOptions> t{std::string(McReduce::kLabel.id)};
    t.option(&McReduceOptions::stage_size, "stage_size",
             "uniform points per stage, drawn in the current intervals")
        .at_least(1);
    t.option(&McReduceOptions::shrink, "shrink",
             "interval width factor after each stage; intervals are centred on the best design "
             "and clipped to the box")
        .above(0.0)
        .at_most(1.0);
    t.option(&McReduceOptions::min_width, "min_width",
             "floor of an interval's width, relative to the original width")
        .range(0.0, 1.0);
    return t;
  }();
  return table;
}

McReduce::McReduce(const Options& options)
    : Solver(std::string(kLabel.id), checked_options_map(options)), options_(options) {}

std::string McReduce::minimize(Evaluator& evaluator, std::uint64_t seed) const {
  Rng rng(seed);
  const std::size_t n = evaluator.dimension();
  const auto box_lower = evaluator.lower();
  const auto box_upper = evaluator.upper();
  std::vector<double> lower(box_lower.begin(), box_lower.end());
  std::vector<double> upper(box_upper.begin(), box_upper.end());
  std::vector<double> best_x(n);
  double best_value = std::numeric_limits<double>::infinity();

  const auto stage_size = static_cast<std::uint64_t>(options_.stage_size);
  const std::size_t batch = std::min<std::uint64_t>(stage_size, kBatchPoints);
  std::vector<double> points(batch * n), values(batch);
  for (;;) {  // ends when the evaluator's budget, target or time limit stops it
    for (std::uint64_t drawn = 0; drawn < stage_size;) {
      const std::size_t count = std::min<std::uint64_t>(
          {batch, stage_size - drawn, std::max<std::uint64_t>(evaluator.remaining(), 1)});
      for (std::size_t i = 0; i < count; ++i)
        for (std::size_t j = 0; j < n; ++j)  // min: rounding must not leave the box
          points[i * n + j] = std::min(rng.uniform(lower[j], upper[j]), upper[j]);
      evaluator.evaluate_batch(std::span(points).first(count * n), std::span(values).first(count));
      for (std::size_t i = 0; i < count; ++i) {
        if (values[i] < best_value) {
          best_value = values[i];
          std::copy_n(points.begin() + static_cast<std::ptrdiff_t>(i * n), n, best_x.begin());
        }
      }
      drawn += count;
      if (evaluator.shows_state()) {  // the box these points were drawn in
        SolverState state;
        state.kind = "box";
        state.note = "the box this stage samples";
        state.lower.push_back(lower);
        state.upper.push_back(upper);
        evaluator.show_state(std::move(state));
      }
    }
    // Until a finite value is seen there is nothing to centre on: keep the whole box.
    if (!std::isfinite(best_value)) continue;
    for (std::size_t j = 0; j < n; ++j) {
      const double floor_width = options_.min_width * (box_upper[j] - box_lower[j]);
      reduce_interval(lower[j], upper[j], best_x[j], options_.shrink, floor_width, box_lower[j],
                      box_upper[j], lower[j], upper[j]);
    }
  }
}

}  // namespace gfo
