// A test of additive separability and a sweep of one-dimensional global searches along the
// coordinates, for an objective f(x) = g_1(x_1) + ... + g_n(x_n): on such a function the
// minimum over each coordinate in turn, the others fixed, is the global minimum, whatever the
// values the others hold. cmaes runs them once between its first run and its restarts
// (cmaes.hpp's `coordinate_search`), as Loshchilov, Schoenauer and Sebag's HCMA (2013, "Bi-
// population CMA-ES algorithms with surrogate models and line searches", GECCO workshop on
// BBOB) runs coordinate-wise line searches (STEP) beside its BIPOP-CMA-ES: a CMA-ES draws and
// adapts in every direction at once and cannot see that a function with a local minimum per
// period and coordinate (BBOB's separable Rastrigin f3 and Bueche-Rastrigin f4, 10^n of them)
// is n one-dimensional problems.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <gfo/solvers/evaluator.hpp>
#include <gfo/solvers/random.hpp>

namespace gfo::coordinate_search {

// How the test and the sweep are sized.
inline constexpr double kSeparableTolerance = 1e-9;  // |interaction| per largest |value|
inline constexpr std::size_t kBatchRows = 256;       // points per batch of the test
inline constexpr std::size_t kGridIntervals = 100;   // first points per coordinate, minus one
inline constexpr std::size_t kCandidates = 3;        // local minima refined per round
inline constexpr std::size_t kMaxRounds = 40;        // refinement rounds per coordinate
inline constexpr double kTolerance = 1e-10;          // smallest gap refined, in box widths
inline constexpr std::size_t kMaxSweeps = 3;         // sweeps of one search

// Whether f looks additively separable around `base`: for every pair of coordinates (i, i + 1
// mod n), with a_i drawn uniformly on coordinate i's side of the box,
// f(base + a_i, a_i+1) - f(base + a_i) - f(base + a_i+1) + f(base) (each a replacing that
// coordinate) is zero up to kSeparableTolerance times the largest |value|. 2 n + 1 evaluations
// in batches of kBatchRows; false if any value is not finite, and for a constrained problem
// without evaluating (its constraints may couple the coordinates). One coordinate is separable.
bool additively_separable(Evaluator& evaluator, std::span<const double> base, Rng& rng);

// One sweep over the coordinates in order, from x (of value `value`): on coordinate j the others
// are held, the kGridIntervals + 1 evenly spaced points of its side of the box are evaluated (one
// batch), and then, round by round, the gaps on either side of the kCandidates lowest local minima
// of the points so far are halved (one batch per round) down to kTolerance of the side, at most
// kMaxRounds rounds; x_j becomes the lowest point. Returns the value of the new x.
// Deterministic. Lets StopRequested pass.
double sweep(Evaluator& evaluator, std::vector<double>& x, double value);

// Sweeps until one lowers the value no more, at most kMaxSweeps. One sweep is enough in exact
// arithmetic; in floating point a coordinate swept while the others are far from their minima
// sees differences below the rounding of f (on BBOB's f2, an ellipsoid of condition 1e6,
// x_1 ends 6e-5 from its minimum, 3e-8 above f_opt in all; a second sweep reaches 1e-13).
// Returns the value of the new x.
double search(Evaluator& evaluator, std::vector<double>& x, double value);

}  // namespace gfo::coordinate_search
