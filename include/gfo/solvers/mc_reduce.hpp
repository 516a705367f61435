// Monte Carlo with interval reduction: the first method of the paper's program GOOD (Segla,
// Kalker-Kalkman, Schwab 1998, Section 3.1), with the user's interactive narrowing of the search
// intervals replaced by a fixed rule.
//
// Method. The run is a sequence of stages. A stage draws `stage_size` independent uniform points
// in the current intervals (the box at first). After each stage every interval is reduced by
// reduce_interval() below: its width is multiplied by `shrink`, but never below `min_width`
// times the variable's original width; the new interval is centred on the best design found so
// far and clipped to the box. Stages repeat until the evaluator stops the run (budget, target or
// time limit); the solver never stops by itself.
//
// The best design is the one with the lowest value the evaluator hands back (for a constrained
// problem the penalised value), so the intervals always contain it.
#pragma once

#include <span>

#include <gfo/solvers/solver.hpp>

namespace gfo {

// The interval-reduction rule shared by mc-reduce and the ga's restarts. Writes into
// [new_lower, new_upper] the interval of width w = max(factor * (upper - lower), floor_width)
// centred on `centre` and clipped to [box_lower, box_upper]. Near a bound the clipped interval is
// narrower than w (at least w / 2, since centre lies in the box); it always contains `centre`.
// Requires box_lower <= centre <= box_upper.
void reduce_interval(double lower, double upper, double centre, double factor, double floor_width,
                     double box_lower, double box_upper, double& new_lower, double& new_upper);

struct McReduceOptions {
  long long stage_size = 1000;  // uniform points drawn in the intervals of one stage
  double shrink = 0.95;         // interval width factor applied after each stage, in (0, 1]
  double min_width = 1e-6;      // floor of an interval's width, relative to its original width

  static const OptionTable<McReduceOptions>& table();
  bool operator==(const McReduceOptions&) const = default;
};

class McReduce final : public Solver {
 public:
  static constexpr SolverLabel kLabel = {
      "mc-reduce", "monte-carlo", "GOOD's Monte Carlo with interval reduction around the best"};
  using Options = McReduceOptions;
  explicit McReduce(const Options& options = {});
  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override;

 private:
  Options options_;
};

}  // namespace gfo
