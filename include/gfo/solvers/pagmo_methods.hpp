// pagmo2's nine methods (pagmo_solver.hpp runs them): each one's solver id, summary and options,
// by pagmo's names and with pagmo's defaults but where noted, and how its options set pagmo's
// algorithm (configure, solvers/pagmo_methods.cpp).
#pragma once

#include <string_view>

#include <gfo/solvers/method_family.hpp>
#include <gfo/solvers/options.hpp>

namespace gfo {

namespace pagmo_adapter {
struct Settings;  // solvers/pagmo/adapter.hpp: the settings pagmo's algorithms are built from
}

enum class PagmoDeVariants { pagmo, all };
inline constexpr EnumName<PagmoDeVariants> kPagmoDeVariants[] = {{PagmoDeVariants::pagmo, "pagmo"},
                                                                 {PagmoDeVariants::all, "all"}};
enum class PagmoCrossover { exponential, binomial, single, sbx };
inline constexpr EnumName<PagmoCrossover> kPagmoCrossovers[] = {
    {PagmoCrossover::exponential, "exponential"},
    {PagmoCrossover::binomial, "binomial"},
    {PagmoCrossover::single, "single"},
    {PagmoCrossover::sbx, "sbx"}};
enum class PagmoMutation { polynomial, gaussian, uniform };
inline constexpr EnumName<PagmoMutation> kPagmoMutations[] = {
    {PagmoMutation::polynomial, "polynomial"},
    {PagmoMutation::gaussian, "gaussian"},
    {PagmoMutation::uniform, "uniform"}};
enum class PagmoSelection { tournament, truncated };
inline constexpr EnumName<PagmoSelection> kPagmoSelections[] = {
    {PagmoSelection::tournament, "tournament"}, {PagmoSelection::truncated, "truncated"}};

inline constexpr long long kPagmoMaxPopulation = 1 << 20;

// Every method's options: its runs.
struct PagmoRunOptions {
  long long population = 0;        // 0: the method's default (PagmoSolver's default_population)
  bool restarts = true;            // a new population when a run ends by itself
  double population_increase = 1;  // factor of the population at each restart
};

// The stopping tolerances of CMA-ES, xNES, SaDE and DE1220: 1e-12 (pagmo: 1e-6, which ends runs
// near f = 1e-6, far above the robot cases' 1e-12).
struct PagmoTolerances {
  double ftol = 1e-12, xtol = 1e-12;
};

struct PagmoCmaesOptions : PagmoRunOptions, PagmoTolerances {
  // -1 takes pagmo's (Hansen's) defaults; sigma0 0.3 of the box (pagmo: 0.5).
  double cc = -1, cs = -1, c1 = -1, cmu = -1, sigma0 = 0.3;
  bool force_bounds = true;
};

struct PagmoXnesOptions : PagmoRunOptions, PagmoTolerances {
  // -1 takes pagmo's defaults (sigma0 -1: pagmo's choice from the box).
  double eta_mu = -1, eta_sigma = -1, eta_b = -1, sigma0 = -1;
  bool force_bounds = true;
};

struct PagmoSadeOptions : PagmoRunOptions, PagmoTolerances {
  long long variant = 2;        // mutation variant 1-18 (2: rand/1/exp)
  long long variant_adptv = 1;  // adaptation 1 (jDE) or 2 (iDE)
};

struct PagmoDe1220Options : PagmoRunOptions, PagmoTolerances {
  PagmoDeVariants allowed_variants = PagmoDeVariants::pagmo;  // the variants it chooses among
  long long variant_adptv = 1;                                // as SaDE's
};

struct PagmoPsoOptions : PagmoRunOptions {
  double omega = 0.7298, eta1 = 2.05, eta2 = 2.05, max_vel = 0.5;
  long long variant = 5, neighb_type = 2, neighb_param = 4;
};

struct PagmoGacoOptions : PagmoRunOptions {
  long long ker = 63;
  double q = 1.0, oracle = 0.0, acc = 0.01;
  long long threshold = 1, n_gen_mark = 7, impstop = 100000, evalstop = 100000;
  double focus = 0.0;
};

struct PagmoSaOptions : PagmoRunOptions {
  double ts = 10.0, tf = 0.1;
  long long n_t_adj = 10, n_range_adj = 1, bin_size = 20;
  double start_range = 1.0;
};

struct PagmoAbcOptions : PagmoRunOptions {
  long long limit = 20;
};

struct PagmoSgaOptions : PagmoRunOptions {
  double cr = 0.9, eta_c = 1.0, m = 0.02, param_m = 1.0;
  long long param_s = 2;
  PagmoCrossover crossover = PagmoCrossover::exponential;
  PagmoMutation mutation = PagmoMutation::polynomial;
  PagmoSelection selection = PagmoSelection::tournament;
};

// The runs' settings, every method's.
void configure_runs(const PagmoRunOptions& options, pagmo_adapter::Settings& settings);

// The methods (method_family.hpp); PagmoMethods below lists them in the order of `gfobench list
// solvers`. configure sets the algorithm and its settings.
struct PagmoCmaes {
  static constexpr std::string_view id = "pagmo-cmaes";
  static constexpr std::string_view summary = "pagmo's CMA-ES (Hansen 2006), restarted";
  using Options = PagmoCmaesOptions;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};
struct PagmoXnes {
  static constexpr std::string_view id = "pagmo-xnes";
  static constexpr std::string_view summary =
      "pagmo's exponential natural evolution strategy, restarted";
  using Options = PagmoXnesOptions;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};
struct PagmoSade {
  static constexpr std::string_view id = "pagmo-sade";
  static constexpr std::string_view summary = "pagmo's self-adaptive DE (jDE/iDE), restarted";
  using Options = PagmoSadeOptions;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};
struct PagmoDe1220 {
  static constexpr std::string_view id = "pagmo-de1220";
  static constexpr std::string_view summary =
      "pagmo's DE with self-adapted variant (pDE), restarted";
  using Options = PagmoDe1220Options;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};
struct PagmoPso {
  static constexpr std::string_view id = "pagmo-pso";
  static constexpr std::string_view summary = "pagmo's particle swarm optimisation";
  using Options = PagmoPsoOptions;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};
struct PagmoGaco {
  static constexpr std::string_view id = "pagmo-gaco";
  static constexpr std::string_view summary = "pagmo's extended ant colony optimisation";
  using Options = PagmoGacoOptions;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};
struct PagmoSa {
  static constexpr std::string_view id = "pagmo-sa";
  static constexpr std::string_view summary =
      "pagmo's simulated annealing (Corana et al. 1987), restarted";
  using Options = PagmoSaOptions;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};
struct PagmoAbc {
  static constexpr std::string_view id = "pagmo-abc";
  static constexpr std::string_view summary = "pagmo's artificial bee colony";
  using Options = PagmoAbcOptions;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};
struct PagmoSga {
  static constexpr std::string_view id = "pagmo-sga";
  static constexpr std::string_view summary = "pagmo's simple genetic algorithm";
  using Options = PagmoSgaOptions;
  static void declare(OptionTable<Options>& table);
  static void configure(const Options& options, pagmo_adapter::Settings& settings);
};

using PagmoMethods = MethodList<PagmoCmaes, PagmoXnes, PagmoSade, PagmoDe1220, PagmoPso, PagmoGaco,
                                PagmoSa, PagmoAbc, PagmoSga>;

}  // namespace gfo
