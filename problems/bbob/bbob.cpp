// The BBOB functions as gfobench problems: names, groups, instance parameter, best known point.
#include <gfo/problems/bbob.hpp>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "problems/bbob/functions.hpp"

namespace gfo {

namespace {

const std::string kSeparable = "separable";
const std::string kModerate = "low or moderate conditioning";
const std::string kIllConditioned = "high conditioning and unimodal";
const std::string kMultiModal = "multi-modal with adequate global structure";
const std::string kWeakStructure = "multi-modal with weak global structure";

const std::vector<BbobFunctionInfo>& table() {
  static const std::vector<BbobFunctionInfo> functions = {
      {1, "Sphere", kSeparable, "unimodal, the easiest"},
      {2, "Ellipsoidal", kSeparable, "unimodal, conditioning 10^6"},
      {3, "Rastrigin", kSeparable, "about 10^D regularly spaced local minima"},
      {4, "Bueche-Rastrigin", kSeparable, "about 10^D local minima, asymmetric"},
      {5, "Linear slope", kSeparable, "linear, optimum at a corner of the box"},
      {6, "Attractive sector", kModerate, "unimodal, highly asymmetric, rotated"},
      {7, "Step ellipsoidal", kModerate, "plateaus, rotated, conditioning 100"},
      {8, "Rosenbrock, original", kModerate, "curved valley, partially separable"},
      {9, "Rosenbrock, rotated", kModerate, "curved valley, rotated"},
      {10, "Ellipsoidal, rotated", kIllConditioned, "conditioning 10^6, rotated"},
      {11, "Discus", kIllConditioned, "one direction 1000 times as sensitive, rotated"},
      {12, "Bent cigar", kIllConditioned, "a thin curved ridge, rotated"},
      {13, "Sharp ridge", kIllConditioned, "a non-differentiable ridge, rotated"},
      {14, "Different powers", kIllConditioned, "sensitivities from |z|^2 to |z|^6, rotated"},
      {15, "Rastrigin, rotated", kMultiModal, "about 10^D local minima, non-separable"},
      {16, "Weierstrass", kMultiModal, "rugged, repetitive, no unique optimum"},
      {17, "Schaffers F7", kMultiModal, "asymmetric, rotated, conditioning 10"},
      {18, "Schaffers F7, moderately ill-conditioned", kMultiModal,
       "asymmetric, rotated, conditioning 1000"},
      {19, "Composite Griewank-Rosenbrock F8F2", kMultiModal, "Griewank of Rosenbrock, rotated"},
      {20, "Schwefel x*sin(x)", kWeakStructure, "2^D promising regions near the corners"},
      {21, "Gallagher's Gaussian 101-me peaks", kWeakStructure,
       "101 random optima, conditioning up to 30"},
      {22, "Gallagher's Gaussian 21-hi peaks", kWeakStructure,
       "21 random optima, conditioning up to 1000"},
      {23, "Katsuura", kWeakStructure, "rugged, more than 10^D local optima"},
      {24, "Lunacek bi-Rastrigin", kWeakStructure, "two funnels, rotated Rastrigin"},
  };
  return functions;
}

}  // namespace

namespace bbob {

Instance make_instance(int function, std::size_t dimension, long long number) {
  Instance instance;
  instance.function = function;
  instance.dimension = dimension;
  instance.number = number;
  instance.seed = instance_seed(function, number);
  instance.f_opt = optimum_value(function, number);
  return instance;
}

FunctionPtr make_function(const Instance& in) {
  switch (in.function) {
    case 1:
      return make_sphere(in);
    case 2:
      return make_ellipsoid(in);
    case 3:
      return make_rastrigin(in);
    case 4:
      return make_bueche_rastrigin(in);
    case 5:
      return make_linear_slope(in);
    case 6:
      return make_attractive_sector(in);
    case 7:
      return make_step_ellipsoid(in);
    case 8:
      return make_rosenbrock(in);
    case 9:
      return make_rosenbrock_rotated(in);
    case 10:
      return make_ellipsoid_rotated(in);
    case 11:
      return make_discus(in);
    case 12:
      return make_bent_cigar(in);
    case 13:
      return make_sharp_ridge(in);
    case 14:
      return make_different_powers(in);
    case 15:
      return make_rastrigin_rotated(in);
    case 16:
      return make_weierstrass(in);
    case 17:
      return make_schaffers(in, 10.0);
    case 18:
      return make_schaffers(in, 1000.0);
    case 19:
      return make_griewank_rosenbrock(in);
    case 20:
      return make_schwefel(in);
    case 21:
      return make_gallagher(in, 101);
    case 22:
      return make_gallagher(in, 21);
    case 23:
      return make_katsuura(in);
    case 24:
      return make_lunacek_bi_rastrigin(in);
    default:
      throw std::invalid_argument("bbob: function f" + std::to_string(in.function) +
                                  " does not exist; expected f1 to f24");
  }
}

}  // namespace bbob

const BbobFunctionInfo& bbob_function_info(int function) {
  if (function < 1 || function > kBbobFunctions)
    throw std::invalid_argument("bbob: function f" + std::to_string(function) +
                                " does not exist; expected f1 to f24");
  return table()[static_cast<std::size_t>(function - 1)];
}

namespace {

// The instance of fF in dimension D that `parameters` name, checked; make_bbob and outline_bbob
// read their parameters here alone.
bbob::Instance read_instance(int function, std::size_t dimension, ParameterReader& parameters) {
  bbob_function_info(function);
  const long long instance = parameters.integer(
      "instance", 1, "COCO's instance number: x_opt, f_opt and rotations", 1, kBbobMaxInstance);
  if (dimension < 2 || dimension > kBbobMaxDimension)
    throw std::invalid_argument("bbob-f" + std::to_string(function) + ": dimension " +
                                std::to_string(dimension) + " is not accepted; expected 2 to " +
                                std::to_string(kBbobMaxDimension));
  return bbob::make_instance(function, dimension, instance);
}

}  // namespace

ProblemOutline outline_bbob(int function, std::size_t dimension, ParameterReader& parameters) {
  const bbob::Instance instance = read_instance(function, dimension, parameters);
  // f20 reports f at its x_opt, which differs from the instance's f_opt; it has no rotation.
  const double best = function == 20 ? bbob::make_function(instance)->f_opt : instance.f_opt;
  return {"", dimension, best};
}

Problem make_bbob(int function, std::size_t dimension, ParameterReader& parameters) {
  const BbobFunctionInfo& info = bbob_function_info(function);
  const bbob::Instance in = read_instance(function, dimension, parameters);
  const long long instance = in.number;
  const bbob::FunctionPtr f = bbob::make_function(in);
  Problem problem;
  problem.variables = plain_variables(dimension);
  problem.lower.assign(dimension, -5.0);
  problem.upper.assign(dimension, 5.0);
  problem.description = "BBOB f" + std::to_string(function) + " " + info.name + " (" + info.group +
                        "; " + info.properties + "), instance " + std::to_string(instance);
  problem.source =
      "Hansen, Finck, Ros & Auger, Real-Parameter Black-Box Optimization Benchmarking 2009: "
      "Noiseless Functions Definitions, INRIA RR-6829, f" +
      std::to_string(function) + "; instances of COCO's bbob suite (bbob2009 generation, seed " +
      std::to_string(bbob::instance_seed(function, instance)) + "); box [-5, 5]^D";
  problem.best_known =
      BestKnown{f->f_opt, f->x_opt,
                function == 20 ? "COCO's x_opt (from its constant 4.2096874633) and f there"
                               : "COCO's f_opt and x_opt of the instance (bbob2009 generation)"};
  const std::size_t work_size = f->work_size;
  problem.objective = [f, work_size](std::span<const double> x) {
    return f->evaluate(x.data(), bbob::workspace(work_size));
  };
  const std::size_t batch_work_size = std::max(f->work_size, f->batch_work_size);
  problem.objective_batch = [f, batch_work_size](std::span<const double> xs,
                                                 std::span<double> values) {
    f->evaluate_many(xs.data(), values.size(), values.data(), bbob::workspace(batch_work_size));
  };
  return problem;
}

}  // namespace gfo
