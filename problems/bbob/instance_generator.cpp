#include "problems/bbob/instance_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gfo::bbob {

namespace {

// One Park-Miller step by Schrage's method, in COCO's integer types (64-bit long, the quotient
// cast to int).
long long park_miller(long long seed) {
  const long long quotient = static_cast<int>(std::floor(static_cast<double>(seed) / 127773.0));
  seed = 16807 * (seed - quotient * 127773) - 2836 * quotient;
  if (seed < 0) seed += 2147483647;
  return seed;
}

}  // namespace

std::vector<double> uniform(std::size_t n, long long seed) {
  if (seed < 0) seed = -seed;
  if (seed < 1) seed = 1;
  long long table[32];
  for (int i = 39; i >= 0; --i) {
    seed = park_miller(seed);
    if (i < 32) table[i] = seed;
  }
  long long current = table[0];
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    seed = park_miller(seed);
    const auto slot = static_cast<int>(std::floor(static_cast<double>(current) / 67108865.0));
    current = table[slot];
    table[slot] = seed;
    r[i] = static_cast<double>(current) / 2.147483647e9;
    if (r[i] == 0.0) r[i] = 1e-99;
  }
  return r;
}

std::vector<double> gaussian(std::size_t n, long long seed) {
  const std::vector<double> u = uniform(2 * n, seed);
  std::vector<double> g(n);
  for (std::size_t i = 0; i < n; ++i) {
    g[i] = std::sqrt(-2 * std::log(u[i])) * std::cos(2 * std::numbers::pi * u[n + i]);
    if (g[i] == 0.0) g[i] = 1e-99;
  }
  return g;
}

RowMatrix rotation(long long seed, std::size_t dimension) {
  const auto d = static_cast<Eigen::Index>(dimension);
  const std::vector<double> g = gaussian(dimension * dimension, seed);
  // Column i of COCO's matrix B (B(k, i) = g[i * d + k]) is row i of `columns`, so that the
  // loops below run along memory; the operations and their order are COCO's.
  RowMatrix columns(d, d);
  for (Eigen::Index i = 0; i < d; ++i)
    for (Eigen::Index k = 0; k < d; ++k)
      columns(i, k) = g[static_cast<std::size_t>(i * d + k)];
  // Modified Gram-Schmidt on the columns, each sum in index order as COCO does. Column i is
  // projected off the final columns j < i in ascending j; a block of columns is projected off
  // each column before the block together, so that their independent sums overlap in time.
  constexpr Eigen::Index kBlock = 8;
  for (Eigen::Index first = 0; first < d; first += kBlock) {
    const Eigen::Index width = std::min(kBlock, d - first);
    for (Eigen::Index j = 0; j < first; ++j) {
      const double* const bj = &columns(j, 0);
      double product[kBlock] = {};
      for (Eigen::Index k = 0; k < d; ++k)
        for (Eigen::Index c = 0; c < width; ++c)
          product[c] += columns(first + c, k) * bj[k];
      for (Eigen::Index c = 0; c < width; ++c) {
        double* const bi = &columns(first + c, 0);
        for (Eigen::Index k = 0; k < d; ++k)
          bi[k] -= product[c] * bj[k];
      }
    }
    for (Eigen::Index i = first; i < first + width; ++i) {
      double* const bi = &columns(i, 0);
      for (Eigen::Index j = first; j < i; ++j) {
        const double* const bj = &columns(j, 0);
        double product = 0.0;
        for (Eigen::Index k = 0; k < d; ++k)
          product += bi[k] * bj[k];
        for (Eigen::Index k = 0; k < d; ++k)
          bi[k] -= product * bj[k];
      }
      double norm2 = 0.0;
      for (Eigen::Index k = 0; k < d; ++k)
        norm2 += bi[k] * bi[k];
      const double norm = std::sqrt(norm2);
      for (Eigen::Index k = 0; k < d; ++k)
        bi[k] /= norm;
    }
  }
  return columns.transpose();
}

std::vector<double> optimum_location(long long seed, std::size_t dimension) {
  std::vector<double> x = uniform(dimension, seed);
  for (double& xi : x) {
    xi = 8 * std::floor(1e4 * xi) / 1e4 - 4;
    if (xi == 0.0) xi = -1e-5;
  }
  return x;
}

long long instance_seed(int function, long long instance) {
  const int base = function == 4 ? 3 : function == 18 ? 17 : function;
  return base + 10000 * instance;
}

double optimum_value(int function, long long instance) {
  const long long seed = instance_seed(function, instance);
  const double g1 = gaussian(1, seed)[0];
  const double g2 = gaussian(1, seed + 1)[0];
  const double rounded = std::floor(100.0 * 100.0 * g1 / g2 + 0.5) / 100.0;
  return std::min(1000.0, std::max(-1000.0, rounded));
}

RowMatrix rotation_scaling_rotation(const RowMatrix& r1, double base, const RowMatrix& r2) {
  const Eigen::Index d = r1.rows();
  Eigen::VectorXd scale(d);
  for (Eigen::Index k = 0; k < d; ++k)
    scale(k) = std::pow(base, 1.0 * static_cast<int>(k) / (static_cast<double>(d) - 1.0));
  // m(i, j) = sum over k of (r1(i, k) * scale(k)) * r2(k, j), in k order as COCO sums it; the
  // scaled rows of r1 and the columns of r2 are laid out along memory first.
  RowMatrix scaled(d, d);
  for (Eigen::Index i = 0; i < d; ++i)
    for (Eigen::Index k = 0; k < d; ++k)
      scaled(i, k) = r1(i, k) * scale(k);
  const RowMatrix r2_columns = r2.transpose();
  constexpr Eigen::Index kBlock = 8;  // sums of m(i, j) computed together, each in k order
  RowMatrix m(d, d);
  for (Eigen::Index i = 0; i < d; ++i) {
    const double* const a = &scaled(i, 0);
    for (Eigen::Index first = 0; first < d; first += kBlock) {
      const Eigen::Index width = std::min(kBlock, d - first);
      double sum[kBlock] = {};
      for (Eigen::Index k = 0; k < d; ++k)
        for (Eigen::Index c = 0; c < width; ++c)
          sum[c] += a[k] * r2_columns(first + c, k);
      for (Eigen::Index c = 0; c < width; ++c)
        m(i, first + c) = sum[c];
    }
  }
  return m;
}

}  // namespace gfo::bbob
