// Pure Monte Carlo search: independent uniform samples in the box, the best one kept. The
// baseline every other solver should beat, and the first method of the paper's program GOOD.
#pragma once

#include <gfo/solvers/solver.hpp>

namespace gfo {

struct MonteCarloOptions {
  long long batch_size = 64;  // points drawn and evaluated together (cuts timing overhead)

  static const OptionTable<MonteCarloOptions>& table();
  bool operator==(const MonteCarloOptions&) const = default;
};

class MonteCarlo final : public Solver {
 public:
  static constexpr SolverLabel kLabel = {"mc", "monte-carlo",
                                         "pure Monte Carlo: uniform samples in the box"};
  using Options = MonteCarloOptions;
  explicit MonteCarlo(const Options& options = {});
  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override;
  // The memory of one batch of points (batch_size x dimension).
  std::optional<std::string> precheck(std::size_t dimension) const override;

 private:
  Options options_;
};

}  // namespace gfo
