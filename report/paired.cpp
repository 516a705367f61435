#include <gfo/report/paired.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <gfo/report/mann_whitney.hpp>

namespace gfo::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double upper_normal_tail(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

// z with upper tail probability p (0 < p < 0.5), by bisection: plenty fast for one call a test.
double normal_quantile_upper(double p) {
  double low = 0.0, high = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (low + high);
    (upper_normal_tail(middle) > p ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

// P(W+ = w) for w = 0..n(n+1)/2 under the null: the number of subsets of {1..n} summing to w,
// over 2^n.
std::vector<double> null_distribution(std::size_t n) {
  const std::size_t top = n * (n + 1) / 2;
  std::vector<double> counts(top + 1, 0.0);
  counts[0] = 1.0;
  for (std::size_t rank = 1; rank <= n; ++rank)
    for (std::size_t w = top; w >= rank; --w)
      counts[w] += counts[w - rank];
  const double total = std::ldexp(1.0, static_cast<int>(n));
  for (auto& c : counts)
    c /= total;
  return counts;
}

double median_of_sorted(const std::vector<double>& sorted) {
  const std::size_t m = sorted.size() / 2;
  return sorted.size() % 2 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
}

}  // namespace

double signed_rank_minimum_p(std::size_t n) {
  return std::min(1.0, 2.0 * std::ldexp(1.0, -static_cast<int>(std::min<std::size_t>(n, 1000))));
}

SignedRankResult signed_rank(const std::vector<double>& differences, double alpha,
                             double tie_tolerance) {
  SignedRankResult r;
  r.n = differences.size();
  if (r.n == 0) {
    r.estimate = r.lower = r.upper = kNaN;
    return r;
  }
  // Walsh averages, for the estimate and its interval.
  std::vector<double> walsh;
  walsh.reserve(r.n * (r.n + 1) / 2);
  for (std::size_t i = 0; i < r.n; ++i)
    for (std::size_t j = i; j < r.n; ++j)
      walsh.push_back(0.5 * (differences[i] + differences[j]));
  std::sort(walsh.begin(), walsh.end());
  r.estimate = median_of_sorted(walsh);

  // Ranks of |d| over the non-zero differences, average ranks for ties.
  std::vector<double> magnitudes;
  std::vector<bool> positive;
  for (const double d : differences)
    if (!tied(d, 0.0, tie_tolerance) && d != 0.0) {
      magnitudes.push_back(std::fabs(d));
      positive.push_back(d > 0);
    }
  r.nonzero = magnitudes.size();
  std::vector<std::size_t> order(r.nonzero);
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return magnitudes[a] < magnitudes[b]; });
  std::vector<double> rank(r.nonzero);
  double tie_term = 0.0;  // sum of t^3 - t over groups of t tied magnitudes
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && tied(magnitudes[order[j]], magnitudes[order[i]], tie_tolerance))
      ++j;
    const double average = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1..j
    for (std::size_t k = i; k < j; ++k)
      rank[order[k]] = average;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  for (std::size_t i = 0; i < r.nonzero; ++i)
    if (positive[i]) r.w_plus += rank[i];

  const double n = static_cast<double>(r.nonzero);
  const double m = static_cast<double>(walsh.size());
  r.exact = r.nonzero <= kExactLimit && tie_term == 0.0 && r.nonzero == r.n;
  if (r.exact) {
    const auto null = null_distribution(r.nonzero);
    const auto w = static_cast<std::size_t>(std::lround(r.w_plus));
    double below = 0.0, above = 0.0;
    for (std::size_t k = 0; k < null.size(); ++k) {
      if (k <= w) below += null[k];
      if (k >= w) above += null[k];
    }
    r.p_value = std::min(1.0, 2.0 * std::min(below, above));
    // k: the smallest w with P(W+ <= w) >= alpha / 2, at least 1.
    std::size_t k = 0;
    double cumulative = 0.0;
    for (; k < null.size(); ++k) {
      cumulative += null[k];
      if (cumulative >= alpha / 2) break;
    }
    k = std::max<std::size_t>(k, 1);
    double below_k = 0.0;  // P(W+ <= k - 1)
    for (std::size_t i = 0; i + 1 <= k; ++i)
      below_k += null[i];
    r.confidence = 1.0 - 2.0 * below_k;
    r.lower = walsh[k - 1];
    r.upper = walsh[walsh.size() - k];
    return r;
  }
  if (r.nonzero == 0) {
    r.p_value = 1.0;
  } else {
    const double mean = n * (n + 1) / 4;
    const double variance = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
    if (variance > 0) {
      const double distance = std::max(0.0, std::fabs(r.w_plus - mean) - 0.5);
      r.p_value = std::min(1.0, 2.0 * upper_normal_tail(distance / std::sqrt(variance)));
    }
  }
  const double z = normal_quantile_upper(alpha / 2);
  const double all = static_cast<double>(r.n);
  const double spread = std::sqrt(all * (all + 1) * (2 * all + 1) / 24);
  const auto k = static_cast<std::size_t>(std::max(1.0, std::floor(m / 2 - z * spread)));
  r.lower = walsh[std::min(k, walsh.size()) - 1];
  r.upper = walsh[walsh.size() - std::min(k, walsh.size())];
  r.confidence = 1.0 - alpha;
  return r;
}

}  // namespace gfo::report
