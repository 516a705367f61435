#include "solvers/ga_frame.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/Dense>

namespace gfo::ga {

Frame Frame::box(std::size_t n) {
  Frame frame;
  frame.dimension = n;
  frame.origin.assign(n, 0.0);
  frame.basis.assign(n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j)
    frame.basis[j * n + j] = 1.0;
  frame.lower.assign(n, 0.0);
  frame.upper.assign(n, 1.0);
  return frame;
}

// The inner loop runs over the designs, which are contiguous in this layout, so that it
// vectorises and no design's sum waits for its own previous step.
void Frame::to_box_units(std::span<const double> u, std::span<double> z) const {
  const std::size_t n = dimension, rows = u.size() / n;
  for (std::size_t k = 0; k < n; ++k)
    std::fill_n(z.begin() + static_cast<std::ptrdiff_t>(k * rows), rows, origin[k]);
  for (std::size_t j = 0; j < n; ++j) {
    const double* uj = u.data() + j * rows;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = basis[j * n + k];
      double* zk = z.data() + k * rows;
#pragma omp simd
      for (std::size_t r = 0; r < rows; ++r)
        zk[r] += a * uj[r];
    }
  }
}

void Frame::to_coordinates(std::span<const double> z, std::span<double> u) const {
  const std::size_t n = dimension;
  const double* axis = basis.data();
  for (std::size_t j = 0; j < n; ++j, axis += n) {
    double value = 0.0;
#pragma omp simd reduction(+ : value)
    for (std::size_t k = 0; k < n; ++k)
      value += axis[k] * (z[k] - origin[k]);
    u[j] = value;
  }
}

Frame principal_frame(std::span<const double> designs, std::size_t dimension, std::size_t best,
                      double margin, double floor_width, std::span<double> coordinates) {
  const std::size_t n = dimension, rows = designs.size() / dimension;
  Frame frame;
  frame.dimension = n;
  frame.origin.assign(n, 0.0);
  for (std::size_t r = 0; r < best; ++r)
    for (std::size_t k = 0; k < n; ++k)
      frame.origin[k] += designs[r * n + k];
  for (double& value : frame.origin)
    value /= static_cast<double>(best);
  // The covariance by plain loops: n and best are small, and Eigen's general product
  // instantiates kernels that draw false uninitialised-use warnings from GCC 12 on AVX-512.
  Eigen::MatrixXd covariance =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t r = 0; r < best; ++r)
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t l = 0; l <= k; ++l)
        covariance(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(l)) +=
            (designs[r * n + k] - frame.origin[k]) * (designs[r * n + l] - frame.origin[l]);
  covariance /= static_cast<double>(best);
  // Only the lower triangle is read.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  const Eigen::MatrixXd& axes = eigen.eigenvectors();  // columns, unit length
  frame.basis.resize(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < n; ++k)
      frame.basis[j * n + k] = axes(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j));

  // The range of every design's coordinates along each axis.
  std::vector<double> low(n, std::numeric_limits<double>::infinity());
  std::vector<double> high(n, -std::numeric_limits<double>::infinity());
  // u_r = basis^T (z_r - origin) for all rows at once, component by component: the inner loop
  // runs along the transposed basis's row, and the rows do not wait for each other.
  std::vector<double> transposed(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < n; ++k)
      transposed[k * n + j] = frame.basis[j * n + k];
  std::fill(coordinates.begin(), coordinates.begin() + static_cast<std::ptrdiff_t>(rows * n), 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double* row_k = transposed.data() + k * n;
    for (std::size_t r = 0; r < rows; ++r) {
      const double offset = designs[r * n + k] - frame.origin[k];
      double* u = coordinates.data() + r * n;
#pragma omp simd
      for (std::size_t j = 0; j < n; ++j)
        u[j] += row_k[j] * offset;
    }
  }
  for (std::size_t r = 0; r < rows; ++r) {
    const double* u = coordinates.data() + r * n;
    for (std::size_t j = 0; j < n; ++j) {
      low[j] = std::min(low[j], u[j]);
      high[j] = std::max(high[j], u[j]);
    }
  }
  frame.lower.resize(n);
  frame.upper.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double width = std::max((1.0 + 2.0 * margin) * (high[j] - low[j]), floor_width);
    const double centre = 0.5 * (low[j] + high[j]);
    // The box [0, 1]^n projects onto the axis through the origin as [box_low, box_high].
    double box_low = 0.0, box_high = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = frame.basis[j * n + k];
      const double to_zero = -a * frame.origin[k], to_one = a * (1.0 - frame.origin[k]);
      box_low += std::min(to_zero, to_one);
      box_high += std::max(to_zero, to_one);
    }
    frame.lower[j] = std::max(box_low, centre - 0.5 * width);
    frame.upper[j] = std::min(box_high, centre + 0.5 * width);
  }
  return frame;
}

}  // namespace gfo::ga
