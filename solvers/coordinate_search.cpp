#include <gfo/solvers/coordinate_search.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace gfo::coordinate_search {

bool additively_separable(Evaluator& evaluator, std::span<const double> base, Rng& rng) {
  const std::size_t n = evaluator.dimension();
  if (evaluator.is_constrained()) return false;
  if (n < 2) return true;
  std::vector<double> drawn(n);
  for (std::size_t j = 0; j < n; ++j)
    drawn[j] = std::clamp(rng.uniform(evaluator.lower()[j], evaluator.upper()[j]),
                          evaluator.lower()[j], evaluator.upper()[j]);
  // Row r: the base (r = 0); the base with coordinate j drawn (r = 1 + j); with j and j + 1
  // drawn (r = 1 + n + j). Evaluated kBatchRows at a time, so that the points take O(n) memory,
  // not O(n^2).
  const std::size_t rows = 2 * n + 1;
  std::vector<double> values(rows), points;
  for (std::size_t first = 0; first < rows; first += kBatchRows) {
    const std::size_t count = std::min(kBatchRows, rows - first);
    points.resize(count * n);
    for (std::size_t k = 0; k < count; ++k) {
      const auto row = points.begin() + static_cast<std::ptrdiff_t>(k * n);
      std::copy(base.begin(), base.end(), row);
      const std::size_t r = first + k;
      if (r >= 1 && r <= n) row[static_cast<std::ptrdiff_t>(r - 1)] = drawn[r - 1];
      if (r > n)
        for (const std::size_t j : {r - 1 - n, (r - n) % n})
          row[static_cast<std::ptrdiff_t>(j)] = drawn[j];
    }
    evaluator.evaluate_batch(points, std::span<double>(values).subspan(first, count));
  }
  double largest = 0.0;
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
    largest = std::max(largest, std::abs(v));
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double interaction =
        values[1 + n + j] - values[1 + j] - values[1 + (j + 1) % n] + values[0];
    if (std::abs(interaction) > kSeparableTolerance * largest) return false;
  }
  return true;
}

double sweep(Evaluator& evaluator, std::vector<double>& x, double value) {
  const std::size_t n = evaluator.dimension();
  std::vector<double> points, values;
  std::vector<std::pair<double, double>> line;  // (x_j, value), sorted by x_j
  std::vector<double> offers;                   // the x_j of a round's new points
  for (std::size_t j = 0; j < n; ++j) {
    const double lower = evaluator.lower()[j], upper = evaluator.upper()[j];
    const double width = upper - lower;
    // Evaluates the x_j of `offers` in one batch, with the other coordinates as in x.
    const auto evaluate = [&] {
      points.resize(offers.size() * n);
      values.resize(offers.size());
      for (std::size_t k = 0; k < offers.size(); ++k) {
        std::copy(x.begin(), x.end(), points.begin() + static_cast<std::ptrdiff_t>(k * n));
        points[k * n + j] = offers[k];
      }
      evaluator.evaluate_batch(points, values);
      for (std::size_t k = 0; k < offers.size(); ++k)
        line.emplace_back(offers[k], values[k]);
      std::sort(line.begin(), line.end());
    };
    line.assign(1, {x[j], value});
    offers.clear();
    for (std::size_t k = 0; k <= kGridIntervals; ++k)
      offers.push_back(k == kGridIntervals
                           ? upper
                           : lower + width * static_cast<double>(k) / double(kGridIntervals));
    evaluate();
    for (std::size_t round = 0; round < kMaxRounds; ++round) {
      // The local minima of the points so far (a point no higher than its neighbours), lowest
      // first (the leftmost of equal values), and the gaps beside the kCandidates lowest.
      std::vector<std::size_t> minima;
      for (std::size_t k = 0; k < line.size(); ++k)
        if ((k == 0 || line[k].second <= line[k - 1].second) &&
            (k + 1 == line.size() || line[k].second <= line[k + 1].second))
          minima.push_back(k);
      std::stable_sort(minima.begin(), minima.end(), [&](std::size_t a, std::size_t b) {
        return line[a].second < line[b].second;
      });
      minima.resize(std::min(minima.size(), kCandidates));
      offers.clear();
      for (const std::size_t k : minima) {
        if (k > 0 && line[k].first - line[k - 1].first > kTolerance * width)
          offers.push_back(0.5 * (line[k - 1].first + line[k].first));
        if (k + 1 < line.size() && line[k + 1].first - line[k].first > kTolerance * width)
          offers.push_back(0.5 * (line[k].first + line[k + 1].first));
      }
      std::sort(offers.begin(), offers.end());
      offers.erase(std::unique(offers.begin(), offers.end()), offers.end());
      if (offers.empty()) break;
      evaluate();
    }
    const auto lowest = std::min_element(
        line.begin(), line.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    x[j] = lowest->first;
    value = lowest->second;
  }
  return value;
}

double search(Evaluator& evaluator, std::vector<double>& x, double value) {
  for (std::size_t k = 0; k < kMaxSweeps; ++k) {
    const double swept = sweep(evaluator, x, value);
    if (!(swept < value)) return value;
    value = swept;
  }
  return value;
}

}  // namespace gfo::coordinate_search
