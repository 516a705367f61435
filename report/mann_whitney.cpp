#include <gfo/report/mann_whitney.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gfo::report {

namespace {

// P(U = u) for u = 0..n1*n2 without ties: the coefficients of the Gaussian binomial
// [n1 + n2 choose n1]_q = prod_{i=1..n1} (1 - q^(n2+i)) / (1 - q^i), each step divided by
// C(n2 + i, i) so that the coefficients stay probabilities (no overflow for large samples).
std::vector<double> exact_distribution(std::size_t n1, std::size_t n2) {
  const std::size_t size = n1 * n2 + 1;
  std::vector<double> c(size, 0.0);
  c[0] = 1.0;
  for (std::size_t i = 1; i <= n1; ++i) {
    const std::size_t shift = n2 + i;
    for (std::size_t k = size; k-- > shift;)
      c[k] -= c[k - shift];  // times (1 - q^(n2+i))
    for (std::size_t k = i; k < size; ++k)
      c[k] += c[k - i];  // over (1 - q^i)
    const double scale = static_cast<double>(i) / static_cast<double>(n2 + i);
    for (double& value : c)
      value *= scale;
  }
  return c;
}

double normal_upper_tail(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

std::string_view to_string(MannWhitneyMethod method) {
  switch (method) {
    case MannWhitneyMethod::auto_select:
      return "auto";
    case MannWhitneyMethod::exact:
      return "exact";
    case MannWhitneyMethod::asymptotic:
      return "asymptotic";
  }
  return "unknown";
}

bool tied(double a, double b, double tie_tolerance) {
  if (a == b) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::fabs(a - b) <= tie_tolerance * std::max(std::fabs(a), std::fabs(b));
}

double minimum_p_value(std::size_t n1, std::size_t n2) {
  if (n1 == 0 || n2 == 0) return 1.0;
  // 1 / C(n1 + n2, k) = prod_{i=1..k} i / (n1 + n2 - k + i), k = min(n1, n2): each factor
  // below 1, so the product never overflows and underflows only to 0 for huge samples.
  const std::size_t k = std::min(n1, n2), n = n1 + n2;
  double inverse = 1.0;
  for (std::size_t i = 1; i <= k; ++i)
    inverse *= static_cast<double>(i) / static_cast<double>(n - k + i);
  return std::min(1.0, 2.0 * inverse);
}

MannWhitneyResult mann_whitney_u(std::span<const double> first, std::span<const double> second,
                                 MannWhitneyMethod method, double tie_tolerance) {
  if (!(tie_tolerance >= 0.0) || !std::isfinite(tie_tolerance))
    throw std::invalid_argument("Mann-Whitney U test: tie_tolerance is " +
                                std::to_string(tie_tolerance) +
                                "; expected a finite relative tolerance >= 0, such as 1e-12");
  const std::size_t n1 = first.size(), n2 = second.size(), n = n1 + n2;
  struct Item {
    double value;
    bool in_first;
  };
  std::vector<Item> items;
  items.reserve(n);
  for (double v : first)
    items.push_back({v, true});
  for (double v : second)
    items.push_back({v, false});
  for (const Item& item : items)
    if (std::isnan(item.value))
      throw std::invalid_argument("Mann-Whitney U test: a sample holds NaN, which has no rank");

  MannWhitneyResult result;
  result.method = method == MannWhitneyMethod::auto_select ? MannWhitneyMethod::exact : method;
  if (n1 == 0 || n2 == 0) return result;

  std::sort(items.begin(), items.end(),
            [](const Item& a, const Item& b) { return a.value < b.value; });
  double rank_sum_first = 0.0;
  double tie_term = 0.0;  // sum of t^3 - t over groups of t tied values
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && tied(items[j].value, items[i].value, tie_tolerance))
      ++j;
    const double t = static_cast<double>(j - i);
    const double average_rank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1..j
    for (std::size_t k = i; k < j; ++k)
      if (items[k].in_first) rank_sum_first += average_rank;
    tie_term += t * t * t - t;
    i = j;
  }
  result.ties = tie_term > 0.0;
  const double n1d = static_cast<double>(n1), n2d = static_cast<double>(n2);
  result.u_first = rank_sum_first - n1d * (n1d + 1.0) / 2.0;
  result.probability_first_larger = result.u_first / (n1d * n2d);
  const double u_max = std::max(result.u_first, n1d * n2d - result.u_first);

  if (method == MannWhitneyMethod::auto_select)
    method =
        !result.ties && n1 * n2 <= 2500 ? MannWhitneyMethod::exact : MannWhitneyMethod::asymptotic;
  result.method = method;
  if (method == MannWhitneyMethod::exact) {
    if (result.ties)
      throw std::invalid_argument(
          "Mann-Whitney U test: the exact method needs samples without ties; use asymptotic");
    const std::vector<double> pmf = exact_distribution(std::min(n1, n2), std::max(n1, n2));
    const auto from = static_cast<std::size_t>(std::llround(u_max));
    double tail = 0.0;  // P(U >= u_max)
    for (std::size_t u = from; u < pmf.size(); ++u)
      tail += pmf[u];
    result.p_value = std::clamp(2.0 * tail, 0.0, 1.0);
    return result;
  }
  const double nd = static_cast<double>(n);
  const double variance = n1d * n2d / 12.0 * ((nd + 1.0) - tie_term / (nd * (nd - 1.0)));
  if (!(variance > 0.0)) return result;  // every value tied: no evidence of a difference
  const double z = (u_max - n1d * n2d / 2.0 - 0.5) / std::sqrt(variance);
  result.p_value = std::clamp(2.0 * normal_upper_tail(z), minimum_p_value(n1, n2), 1.0);
  return result;
}

std::vector<double> holm_adjust(std::span<const double> p_values) {
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double scaled = static_cast<double>(m - i) * p_values[order[i]];
    running = std::max(running, std::min(1.0, scaled));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

}  // namespace gfo::report
