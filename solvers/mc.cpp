#include <gfo/solvers/mc.hpp>

#include <stdexcept>

#include <gfo/solvers/random.hpp>

namespace gfo {

const OptionTable<MonteCarloOptions>& MonteCarloOptions::table() {
  static const OptionTable<MonteCarloOptions> table = [] {
    OptionTable<MonteCarloOptions> t{std::string(MonteCarlo::kLabel.id)};
    t.option(&MonteCarloOptions::batch_size, "batch_size", "points drawn and evaluated together")
        .at_least(1);
    return t;
  }();
  return table;
}

MonteCarlo::MonteCarlo(const Options& options)
    : Solver(std::string(kLabel.id), checked_options_map(options)), options_(options) {}

std::string MonteCarlo::minimize(Evaluator& evaluator, std::uint64_t seed) const {
  Rng rng(seed);
  const std::size_t n = evaluator.dimension();
  const auto lower = evaluator.lower();
  const auto upper = evaluator.upper();
  const auto batch = static_cast<std::size_t>(options_.batch_size);
  std::vector<double> points(batch * n), values(batch);
  for (;;) {  // ends when the evaluator's budget, target or time limit stops it
    const std::size_t count = std::min<std::uint64_t>(batch, evaluator.remaining());
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t j = 0; j < n; ++j)
        points[i * n + j] = rng.uniform(lower[j], upper[j]);
    evaluator.evaluate_batch(std::span(points).first(count * n), std::span(values).first(count));
  }
}

std::optional<std::string> MonteCarlo::precheck(std::size_t dimension) const {
  return memory_precheck(
      id(), "batch_size", std::to_string(options_.batch_size),
      static_cast<double>(options_.batch_size) * 8.0 * (static_cast<double>(dimension) + 1));
}

}  // namespace gfo
