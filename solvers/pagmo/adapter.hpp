// The boundary between gfobench and pagmo2 (Debian's libpagmo-dev 2.18).
//
// pagmo's headers put Eigen objects (CMA-ES's and xNES's state) into its classes, and Debian's
// libpagmo is compiled for generic x86-64: code that includes those headers compiled with
// -march=native (AVX alignment) lays them out differently from the library and breaks at run
// time. So pagmo is included in one source only, solvers/pagmo/adapter.cpp, compiled as its own
// target (gfo_pagmo_adapter) without -march=native and without EIGEN_DONT_VECTORIZE, and this
// header, all that the rest of gfobench sees of it, has nothing but plain numbers, strings,
// vectors and std::function. It must never include pagmo or Eigen (tests/solvers/pagmo_test.cpp
// fails to compile if it does).
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gfo::pagmo_adapter {

enum class Algorithm { cmaes, xnes, sade, de1220, pso, gaco, simulated_annealing, bee_colony, sga };

// Every setting of the nine algorithms, by pagmo's names; each algorithm reads its own.
struct Settings {
  Algorithm algorithm = Algorithm::cmaes;
  unsigned population = 1;             // of the first run, resolved (at least 1)
  bool restarts = true;                // a new population when a run ends by itself
  double population_increase = 1.0;    // factor of the population at each restart
  unsigned max_population = 1u << 20;  // restarts grow the population up to this
  // cmaes: cc, cs, c1, cmu (-1: pagmo's defaults), sigma0; xnes: eta_mu, eta_sigma, eta_b,
  // sigma0; cmaes, xnes, sade, de1220: ftol, xtol. cmaes, xnes: force_bounds.
  double cc = -1, cs = -1, c1 = -1, cmu = -1, sigma0 = 0.3;
  double eta_mu = -1, eta_sigma = -1, eta_b = -1;
  double ftol = 1e-6, xtol = 1e-6;
  bool force_bounds = true;
  // sade: variant (1-18), variant_adptv (1: jDE, 2: iDE); de1220: allowed_variants, variant_adptv
  unsigned variant = 2, variant_adptv = 1;
  std::vector<unsigned> allowed_variants;
  // pso
  double omega = 0.7298, eta1 = 2.05, eta2 = 2.05, max_vel = 0.5;
  unsigned pso_variant = 5, neighb_type = 2, neighb_param = 4;
  // gaco
  unsigned ker = 63;
  double q = 1.0, oracle = 0.0, acc = 0.01;
  unsigned threshold = 1, n_gen_mark = 7, impstop = 100000, evalstop = 100000;
  double focus = 0.0;
  // simulated_annealing
  double ts = 10.0, tf = 0.1;
  unsigned n_t_adj = 10, n_range_adj = 1, bin_size = 20;
  double start_range = 1.0;
  // bee_colony
  unsigned limit = 20;
  // sga
  double cr = 0.9, eta_c = 1.0, m = 0.02, param_m = 1.0;
  unsigned param_s = 2;
  std::string crossover = "exponential", mutation = "polynomial", selection = "tournament";
};

struct Problem {
  std::vector<double> lower, upper;
  // The value at a point of the box; whatever it throws ends the run and is rethrown by
  // minimize() unchanged.
  std::function<double(const std::vector<double>&)> objective;
  // Evaluations left (to size each run's generations).
  std::function<std::uint64_t()> remaining;
};

// pagmo refused the settings or the population ("pagmo refused: " and pagmo's message).
class Refusal : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs `settings.algorithm` on `problem` (see pagmo_solver.hpp for the scheme) until the
// objective throws, which is rethrown, or, with restarts off, until the first run ends by
// itself: then the message says so. pagmo's own refusals (a population too small for the
// method, a setting out of range) become Refusal.
std::string minimize(const Settings& settings, const Problem& problem, std::uint64_t seed);

}  // namespace gfo::pagmo_adapter
