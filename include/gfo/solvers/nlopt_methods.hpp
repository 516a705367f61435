// NLopt's methods (nlopt_solver.hpp runs them): each one's solver id, summary and options. Their
// options come in four shapes: the global methods with a population (CRS2, ISRES, ESCH); DIRECT
// and DIRECT-L; the local methods (BOBYQA, Nelder-Mead, Subplex, COBYLA), which restart; and
// MLSL, which runs a local method from points of its own.
#pragma once

#include <string_view>

#include <gfo/solvers/method_family.hpp>
#include <gfo/solvers/options.hpp>

namespace gfo {

enum class NloptMethod {
  crs2,
  isres,
  direct,
  direct_l,
  esch,
  bobyqa,
  neldermead,
  sbplx,
  cobyla,
  mlsl_lds
};

// The local methods MLSL can run (option local_method).
enum class NloptLocal { bobyqa, neldermead, sbplx, cobyla };
inline constexpr EnumName<NloptLocal> kNloptLocals[] = {{NloptLocal::bobyqa, "bobyqa"},
                                                        {NloptLocal::neldermead, "neldermead"},
                                                        {NloptLocal::sbplx, "sbplx"},
                                                        {NloptLocal::cobyla, "cobyla"}};

inline constexpr long long kNloptMaxPopulation = 100000000;

// The global methods' tolerances, all of DIRECT's options.
struct NloptGlobalOptions {
  double xtol_rel = 0.0;  // NLopt's relative x tolerance; 0 = off, the budget decides
  double ftol_rel = 0.0;  // NLopt's relative f tolerance; 0 = off, the budget decides
};

struct NloptPopulationOptions : NloptGlobalOptions {
  long long population = 0;  // 0 = NLopt's default
};

// The tolerances of a local run (a local method's, or MLSL's): small enough that a run stuck in
// a local minimum gives way to the next (nlopt_solver.hpp).
struct NloptLocalRunOptions {
  double xtol_rel = 1e-10;
  double ftol_rel = 0.0;
  double xtol_abs = 1e-12;    // absolute x tolerance, a fraction of each side of the box; 0 = off
  double initial_step = 0.0;  // first step, a fraction of each side of the box; 0 = NLopt's
};

struct NloptLocalOptions : NloptLocalRunOptions {
  bool restarts = true;  // restart from a uniform point when converged
};

struct NloptMlslOptions : NloptLocalRunOptions {
  long long population = 0;  // points per iteration; 0 = NLopt's default
  NloptLocal local_method = NloptLocal::bobyqa;
};

// The shapes: a method's options and their declarations (solvers/nlopt_methods.cpp).
struct NloptPopulationMethod {
  using Options = NloptPopulationOptions;
  static void declare(OptionTable<Options>& table);
};
struct NloptDirectMethod {
  using Options = NloptGlobalOptions;
  static void declare(OptionTable<Options>& table);
};
struct NloptLocalMethod {
  using Options = NloptLocalOptions;
  static void declare(OptionTable<Options>& table);
};

// The methods (method_family.hpp); NloptMethods below lists them in the order of `gfobench list
// solvers`.
struct NloptCrs2 : NloptPopulationMethod {
  static constexpr std::string_view id = "nlopt-crs2";
  static constexpr std::string_view summary = "GN_CRS2_LM: controlled random search";
  static constexpr NloptMethod method = NloptMethod::crs2;
};
struct NloptIsres : NloptPopulationMethod {
  static constexpr std::string_view id = "nlopt-isres";
  static constexpr std::string_view summary = "GN_ISRES: ranking ES, constrained";
  static constexpr NloptMethod method = NloptMethod::isres;
};
struct NloptDirect : NloptDirectMethod {
  static constexpr std::string_view id = "nlopt-direct";
  static constexpr std::string_view summary = "GN_DIRECT: dividing rectangles";
  static constexpr NloptMethod method = NloptMethod::direct;
};
struct NloptDirectL : NloptDirectMethod {
  static constexpr std::string_view id = "nlopt-direct-l";
  static constexpr std::string_view summary = "GN_DIRECT_L: locally biased DIRECT";
  static constexpr NloptMethod method = NloptMethod::direct_l;
};
struct NloptEsch : NloptPopulationMethod {
  static constexpr std::string_view id = "nlopt-esch";
  static constexpr std::string_view summary = "GN_ESCH: evolution strategy";
  static constexpr NloptMethod method = NloptMethod::esch;
};
struct NloptMlslLds {
  static constexpr std::string_view id = "nlopt-mlsl-lds";
  static constexpr std::string_view summary =
      "G_MLSL_LDS: multi-level single linkage, Sobol starts, local method";
  static constexpr NloptMethod method = NloptMethod::mlsl_lds;
  using Options = NloptMlslOptions;
  static void declare(OptionTable<Options>& table);
};
struct NloptBobyqa : NloptLocalMethod {
  static constexpr std::string_view id = "nlopt-bobyqa";
  static constexpr std::string_view summary =
      "LN_BOBYQA: Powell's quadratic models in a box, restarted";
  static constexpr NloptMethod method = NloptMethod::bobyqa;
};
struct NloptNelderMead : NloptLocalMethod {
  static constexpr std::string_view id = "nlopt-neldermead";
  static constexpr std::string_view summary = "LN_NELDERMEAD: Nelder-Mead simplex, restarted";
  static constexpr NloptMethod method = NloptMethod::neldermead;
};
struct NloptSbplx : NloptLocalMethod {
  static constexpr std::string_view id = "nlopt-sbplx";
  static constexpr std::string_view summary =
      "LN_SBPLX: Rowan's Subplex (Nelder-Mead on subspaces), restarted";
  static constexpr NloptMethod method = NloptMethod::sbplx;
};
struct NloptCobyla : NloptLocalMethod {
  static constexpr std::string_view id = "nlopt-cobyla";
  static constexpr std::string_view summary =
      "LN_COBYLA: Powell's linear approximations, constrained, restarted";
  static constexpr NloptMethod method = NloptMethod::cobyla;
};

using NloptMethods =
    MethodList<NloptCrs2, NloptIsres, NloptDirect, NloptDirectL, NloptEsch, NloptMlslLds,
               NloptBobyqa, NloptNelderMead, NloptSbplx, NloptCobyla>;

}  // namespace gfo
