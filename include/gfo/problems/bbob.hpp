// COCO's BBOB noiseless suite: the 24 functions of Hansen, Finck, Ros and Auger, "Real-Parameter
// Black-Box Optimization Benchmarking 2009: Noiseless Functions Definitions" (INRIA RR-6829),
// with COCO's instances, as problems for the registry (ids "bbob-f15-10",
// "bbob-f15-10:instance=3").
//
// Contract:
// - make_bbob(F, D, parameters) is fF in dimension 2 <= D <= kBbobMaxDimension on the box [-5,
// 5]^D; the integer
//   parameter "instance" (1 to kBbobMaxInstance, default 1) is COCO's instance number. Instance K
//   of fF in dimension D is the same function as instance K of COCO's `bbob` suite and of
//   IOHexperimenter's BBOB problems: the same x_opt, f_opt and rotations, from COCO's bbob2009
//   instance generation. Values agree with COCO's to 1e-11 relative or better (5e-12 for f16,
//   Weierstrass, 1e-12 or better for the others): the arithmetic is COCO's, unfused; exp, log,
//   sin and cos come from glibc's vector library, and f21/f22 find the highest peak on the
//   logarithms.
// - Beyond COCO's range (its buffers hold rotations up to D = 44) the same formulas continue;
//   for D > 64, f19's x_opt is its true optimum R^T 1 / (2 max(1, sqrt(D) / 8)) where COCO's code
//   would report a point off it; f13 stays RR-6829's and COCO's (one linear coordinate for
//   every D; IOHexperimenter takes ceil(D / 40) above D = 40).
// - best_known is COCO's optimum: value f_opt, point x_opt as COCO reports it (for f5 the corner
//   the slope points to, for f9 and f19 the point where z = 1, for f20 the point of COCO's
//   constant 4.2096874633 and f there, as COCO reports them, for f24 the point 1.25 sign(g)).
// - objective and objective_batch give the same bits; neither allocates once a thread has
//   evaluated a point of that dimension (work space is per thread).
// - outline_bbob(F, D, parameters) is make_bbob's dimension and best known value, read from the
//   same parameters, without building the rotations (f20's value, f at its x_opt, is computed).
// - Throws std::invalid_argument for F outside 1..24, D outside 2..kBbobMaxDimension or a bad
//   instance.
#pragma once

#include <cstddef>
#include <string>

#include <gfo/common/parameters.hpp>
#include <gfo/problems/problem.hpp>

namespace gfo {

inline constexpr int kBbobFunctions = 24;
// Keeps every seed COCO derives (F + 10000 K + 1000000 + 1000 * peak) below 2^31 - 1, the
// generator's modulus.
inline constexpr long long kBbobMaxInstance = 100000;
// The largest dimension accepted, beyond bbob-largescale's 640 (COCO's largest, reached there with
// block rotations, another suite). A rotated function keeps one or two full D x D rotations and
// builds each in O(D^3) operations summed in COCO's fixed order: at 1000, 8 MB each and about
// 2 s for f15's two and their product; beyond, an id would cost memory and time rather than
// describe a problem.
inline constexpr std::size_t kBbobMaxDimension = 1000;

struct BbobFunctionInfo {
  int number = 0;
  std::string name;        // RR-6829's name, e.g. "Rastrigin, rotated"
  std::string group;       // COCO's group, e.g. "multi-modal with adequate global structure"
  std::string properties;  // what RR-6829 says of it, in brief, e.g. "about 10^D local minima"
};

// Throws std::invalid_argument for a function number outside 1..24.
const BbobFunctionInfo& bbob_function_info(int function);

Problem make_bbob(int function, std::size_t dimension, ParameterReader& parameters);
ProblemOutline outline_bbob(int function, std::size_t dimension, ParameterReader& parameters);

}  // namespace gfo
