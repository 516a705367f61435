// The covariance matrix adaptation evolution strategy, (mu/mu_w, lambda)-CMA-ES, as in Hansen,
// "The CMA Evolution Strategy: A Tutorial" (2016, arXiv:1604.00772; "the tutorial" below), with
// the IPOP and BIPOP restart strategies.
//
// One generation (the tutorial's Section 4.3, its Table 1 for the defaults): lambda points
// x_k = m + sigma B D z_k, z_k ~ N(0, I), are drawn and evaluated in one
// Evaluator::evaluate_batch; the mu = floor(lambda / 2) best give the new mean
// m' = m + sigma sum w_i y_i (y_i = B D z_i, eqs. 38-42 with c_m = 1) with the log weights
// w_i ~ ln((lambda + 1) / 2) - ln i (eq. 49, i <= mu, summing to one); the evolution paths p_sigma
// (eq. 43, with C^-1/2 y_w = B z_w) and p_c (eq. 45, with the h_sigma stall), cumulative
// step-size adaptation (eq. 44) and the rank-one plus rank-mu update of C (eq. 47, with the
// (1 - h_sigma) c_1 c_c (2 - c_c) correction). With `active` (the default) the rank-mu update is
// the active one (Jastrebski and Arnold 2006; Hansen and Ros 2010; the tutorial's eqs. 46-53):
// the lambda - mu worst samples enter with the negative weights w_i ~ ln((lambda + 1) / 2) - ln i,
// scaled so that their magnitudes sum to min(1 + c_1 / c_mu, 1 + 2 mueff^- / (mueff + 2),
// (1 - c_1 - c_mu) / (n c_mu)), each times n / ||C^-1/2 y_i||^2, and C decays by
// c_mu sum_i w_i instead of c_mu. The last of the three bounds keeps C positive definite only
// with the C^-1/2 of the C being updated: ||z_i||^2 is that while B and D are current; after a
// postponed decomposition (below) ||C^-1/2 y_i||^2 comes from a Cholesky factor of the current C
// (O(n^3 / 6), in a fixed order). With ||z_i||^2 of an older C, C lost positive definiteness:
// on BBOB's f4 in 3-D (a decomposition every 4th generation) 6 of 8 single runs ended by
// ConditionCov within 35 to 455 evaluations, and restarts were wasted in every dimension.
// Why on: on BBOB in 10-D (instances 1-5, 1e5 * D) aRT at 1e-8
// falls by 1.2-1.9x on f10-f12, f16, f17, f19, f20 and f22 (f11 2.81e3 against 5.41e3, f17 2.73e4
// against 4.32e4) and the share of pairs solved on f3, f10-f12, f15-f17, f19-f23 goes from 91.3 %
// to 93.8 %; it is slower on f15 (1.31e5 against 1.05e5) and f21 (6.9e4 against 4.5e4).
// Defaults: lambda = 4 + floor(3 ln n),
// c_sigma = (mueff + 2) / (n + mueff + 5), d_sigma = 1 + 2 max(0, sqrt((mueff - 1) / (n + 1)) - 1)
// + c_sigma, c_c = (4 + mueff / n) / (n + 4 + 2 mueff / n), c_1 = 2 / ((n + 1.3)^2 + mueff),
// c_mu = min(1 - c_1, 2 (1/4 + mueff + 1/mueff - 2) / ((n + 2)^2 + mueff)) (see
// cmaes::Parameters). B and D come from Eigen's SelfAdjointEigenSolver, and, as the tutorial
// recommends for O(n^2) work per generation, lazily: every max(1, floor(lazy_gap / (n (c_1 +
// c_mu)))) generations; in between the last B and D are used (for sampling, C^-1/2 and the stop
// rules). The tutorial's lazy_gap is 0.1 (its 1 / (10 n (c_1 + c_mu))), pycma's 0.5; the default
// here is 2: at n = 40 the tutorial's rule gives a decomposition every generation (c_1 + c_mu is
// 4.6e-3 for lambda = 15), which then took 63 % of the solver's time on sphere-40 (perf, 1e5
// evaluations; 30 % on sphere-10); with 2 it takes 39 % (16 % on sphere-10), and the
// evaluations to 1e-8 on a 40-D ellipsoid of condition 1e6 stay the same within 2 % (seeds 1-3:
// 65850, 64845, 66675 with 0.1; 65580, 66780, 67515 with 2). In 10-D the default decomposes
// every 5 generations for lambda = 10. The Cholesky factor of the generations in between costs
// less than a decomposition: on rosenbrock-40 (20000 evaluations, one run, twice) the solver took
// 0.08-0.10 s with it, 0.23-0.26 s with a decomposition every generation (lazy_gap 0.1). Nor
// does the fresher B help on BBOB: in 10-D (COCO's protocol as for the restarts below, seeds 1-3)
// a decomposition every generation (lazy_gap 0.5 or 0.1, the same there) solves 0.8940, 0.8849,
// 0.8861 of the pairs against 0.8984, 0.8963, 0.8950, with f17 faster (aRT at 1e-8 3.0e4,
// 2.8e4, 3.1e4 against 3.4e4, 3.0e4, 3.2e4) and f19 slower (8 to 12 of 15 trials solved
// against 11 to 13).
// A flat generation (the best value equal to the ceil(0.7 lambda)-th) multiplies sigma by
// exp(0.2 + c_sigma / d_sigma), as the tutorial's purecmaes.m does.
//
// The search space. Every variable is scaled to its box, u_j = (x_j - lower_j) / (upper_j -
// lower_j), so that variables of very different ranges (the robot's spring stiffness in N/m
// beside its lengths in m) weigh the same, and CMA-ES works on an unbounded genotype y in these
// units. Every point evaluated is in the box; `box` says how a sample y outside it is handled.
//
// box = penalty (the default): the sample is evaluated at its nearest point of the box,
// clamp(y, 0, 1), and ranked by f(clamp(y)) + sum_j gamma_j (y_j - clamp(y_j))^2 / n, the box
// penalty of Hansen, Niederberger, Guzzella and Koumoutsakos 2009 (IEEE TEC 13(1), Section IV-B;
// pycma's BoundPenalty): dfit is the median of the last 20 + 3 n / lambda interquartile ranges of
// a generation's values, each over the mean variance sigma^2 C_jj; the weights start at 2 dfit
// in the first generation; each generation gamma_j grows by exp(tanh(e / 3) / 2)^damp where the
// mean lies e > 0 standard deviations beyond 3 max(1, sqrt(n) / mueff) outside the box, and every
// gamma_j above 5 dfit shrinks by exp(-1 / 3)^damp, damp = min(1, mueff / (10 n)). Inside the box
// the problem is unchanged, and near a bound the search sees f itself, not a flattened copy; an
// optimum on the bound is reached by samples beyond it (their repair lies on the bound). Why the
// default: against the transformation below, with everything else as it was (5-D, instances
// 1-3), aRT at 1e-8 on BBOB f10, f11, f12 fell from 3.58e3, 5.66e3, 7.50e3 to 1.67e3, 1.08e3,
// 3.49e3 evaluations (with the active update and the restarts of this version) and on f5 (the
// optimum in a corner) from 913 to 99; a distribution wider than the box saw the periodic map fold
// the function onto itself, with no global structure left.
//
// box = transform: y is mapped onto the box by u = T(y), pycma's BoundTransform (the periodic
// linear-quadratic BoxConstraintsLinQuadTransformation, cmaes::to_unit_box): the identity on
// [a, 1 - a], quadratic on the margins [-a, a] and [1 - a, 1 + a] (continuous, with a continuous
// first derivative, reaching the bound exactly), mirrored beyond them and periodic with period
// 2 (1 + 2 a), a = 0.05 (pycma's margin min(w / 2, (1 + |bound|) / 20) for the box [-1, 1],
// relative to the width). Why this rather than a penalty or a repair: f(lower + (upper - lower)
// T(y)) is an ordinary function on all of R^n, so the distribution, the ranking and every
// update see exactly what was evaluated (no repaired point differs from its sample, no penalty
// weight to choose), every sample is feasible, the bounds can be reached, and inside the box
// away from the margins the problem is unchanged. The price: near a bound the function is
// flattened (quadratically), and a distribution much wider than the box sees it folded.
// The initial mean of every run is the best of `start_points` points drawn uniformly in the box and
// evaluated (0, the default: lambda of that run, as pagmo's CMA-ES starts from the best of its
// first population; 1: one uniform point, not evaluated, as Hansen 2009), mapped back through T's
// inverse with box = transform; sigma0 = `sigma0` in the scaled units, i.e. that fraction of every
// side's width. The default 0.2 is Hansen 2009's sigma0 = 2 on BBOB's [-5, 5]: against 0.3 (the
// earlier default) on BBOB in 10-D (instances 1-5, 1e5 * D) the share of (function, target) pairs
// solved on f1, f2, f5-f8, f10-f15, f17-f20, f23 is 100 % against 99.3 %, aRT at 1e-8 on f21 2.33e4
// against 7.0e4, f22 1.04e5 against 2.06e5, f16 6.15e4 against 6.87e4 (instances 1-8), f19
// 7.9e5 against 9.4e5; slower on f7, f17, f18, f20 (f17 3.46e4 against 2.73e4). Why lambda points:
// on BBOB f21 (Gallagher's 101 peaks) in 5-D, aRT at 1e-8 fell from 4.48e4 to 1.04e4 with the other
// changes of this version; the cost is one generation a run. With one uniform point
// (start_points = 1) BBOB in 10-D (seeds 1-3 as for the restarts below) solves 0.8926, 0.8858,
// 0.8842 of the pairs against 0.8984, 0.8963, 0.8950: f16, f17 and f20 are faster (f17's aRT at
// 1e-8 3.0e4 against 3.2e4 on average), f19 and f22 lose trials (f22 12 to 14 of 15 solved
// against 15); one point for the large runs only gives 0.8832, 0.8875, 0.8791, for the small
// runs only 0.8867, 0.8893, 0.8888.
//
// Stop rules of one run (Auger and Hansen 2005, "A restart CMA evolution strategy with
// increasing population size", CEC 2005; Hansen 2009, "Benchmarking a BI-population CMA-ES on
// the BBOB-2009 function testbed", GECCO workshop), checked after each generation, in this order:
//   TolHistFun     the range of the best values of the last 10 + ceil(30 n / lambda) generations
//                  is below `tol_hist_fun` (needs that many generations);
//   TolFun         the range of this generation's values and of those best values (as many as
//                  there are) is below `tol_fun`;
//   WorseThanBest  (restarts only) the values of TolFun's range span less than `tol_worse`
//                  times the distance of their lowest above the best value of the earlier
//                  runs, after TolHistFun's generations: the run has settled in a basin that is
//                  not going to beat them. It is TolFun relative to that distance; TolFun alone
//                  (1e-12) would first converge the run to the bottom of its basin, about two
//                  thirds of such a run. Why 0.01: on BBOB (as for the restarts below) the
//                  shares are 0.9853, 0.9579, 0.9192, 0.8872 without the rule (tol_worse 0)
//                  against 0.9854, 0.9681, 0.9278, 0.8966, and aRT at 1e-8 in 10-D (seeds 1-3)
//                  f21 8.5e4, 5.3e4, 8.5e4 against 1.9e4, 7.9e4, 4.8e4, f17 3.5e4, 3.4e4, 3.5e4
//                  against 3.4e4, 3.0e4, 3.2e4; on f21 in 10-D (seeds 1-8, an earlier version)
//                  0.1 stopped too soon (6.9e4), 0.001 was as 0.01 (4.8e4 and 4.9e4);
//   TolX           sigma sqrt(C_jj) and sigma |p_c,j| are below `tol_x` * sigma0 for every j
//                  (default 1e-15, not Hansen 2009's 1e-12: in these scaled units 1e-12 sigma0
//                  is 2e-11 on ackley-10's box [-32.768, 32.768], where every run then stopped
//                  at f ~ 2.5e-11; with 1e-15 the runs go on to f ~ 1e-13, the double precision
//                  limit of Ackley's cancelling terms, and end by TolFun or NoEffectCoord);
//   NoEffectAxis   adding 0.1 sigma sqrt(d_i) b_i (i = generation mod n) leaves m unchanged;
//   NoEffectCoord  adding 0.2 sigma sqrt(C_jj) leaves m_j unchanged for some j;
//   ConditionCov   the condition number of C exceeds `max_condition` (or an eigenvalue is not
//                  positive), checked at each eigendecomposition;
//   Stagnation     over the last 20 % of the generations (at least 120 + 30 n / lambda, at
//                  most 20000), the median of the 20 newest best values and that of the 20
//                  newest median values are no better than those of the 20 oldest;
//   TolUpSigma     sigma / (the run's initial sigma) > `tol_up_sigma` * sqrt(largest
//                  eigenvalue of C), or a sample is not finite. It ends the large runs that
//                  creep on BBOB's f19 (sigma grows while C shrinks): in 10-D (campaign
//                  seeds 1-8 as for the restarts below, 120 trials) 81 are solved with 1e20
//                  and with 1e10, 45 without the rule (1e300) and 18 with 1e5;
//   SmallBudget    (BIPOP's small-population runs only) the run has used half of the
//                  evaluations spent so far in the large-population regime (pycma's fmin rule).
//
// Restarts (`restarts`). "none": one run, and the solver returns when a rule stops it. "ipop"
// (Auger and Hansen 2005): each restart draws a new start (above), starts from sigma0 and
// multiplies lambda by `population_increase`. "bipop" (Hansen 2009, as pycma's fmin implements
// it, with the budget rule of Loshchilov's NBIPOP-aCMA-ES, 2013): after the first run (default
// lambda, accounted to the small regime), the regime that has used less than its share of the
// evaluations so far runs next: the regime whose run found the best value so far may use
// `budget_ratio` (default 3) times the evaluations of the other (budget_ratio = 1 is Hansen 2009:
// the regime with fewer evaluations runs; NBIPOP's is 2). Large: lambda = lambda_def *
// increase^k at the k-th large run, sigma0; small: with probability `global_share` (default
// 0.5) lambda_def and sigma0, a restart like pagmo's, otherwise Hansen 2009's draw,
// lambda = floor(lambda_def (lambda_last_large / lambda_def)^(U^2)),
// sigma = sigma0 * 10^(-2 U') (U, U' uniform in [0, 1]); either at most the SmallBudget above.
// Why these: on BBOB (COCO's protocol, f1-f24, instances 1-15, 1e5 * D evaluations, campaign
// seeds 1-3), the share of (function, target) pairs solved in 2, 3, 5 and 10-D is 0.9854,
// 0.9681, 0.9278, 0.8966 with this version's defaults; with budget_ratio 2 0.9846, 0.9627,
// 0.9287, 0.8905, with 4 0.9884, 0.9633, 0.9221, 0.8919 (with 5, 10-D over seeds 1-8: 0.8874
// against the default's 0.8916); with global_share 0 (Hansen's draw alone) 0.9848, 0.9516,
// 0.9204, 0.8922, with 0.25 0.9840, 0.9553, 0.9244, 0.8947, with 0.75 0.9887, 0.9619, 0.9288,
// 0.8931. The default population from sigma0 solves the functions of weak
// global structure by many cheap restarts from far apart (Bueche-Rastrigin's f4 in 3-D, f24 in
// 2-D, Gallagher's f21), Hansen's draw of larger lambda and mostly smaller sigma (median
// sigma0 / 10) is what Katsuura's f23 needs (10-D, seed 1, in earlier measurements with a
// decomposition every generation and no global runs: 15 of 15 trials solved, against 5 with
// sigma0 10^(-U'), 10 with lambda_def and 0 with lambda_def and sigma0 only), and the large
// regime f15-f20. The population grows at most `max_increases` times (Hansen 2009: 9 restarts,
// up to 512 lambda_def for a factor 2); later large runs keep that size. Why a factor 2 (means
// over campaign seeds 1-8; with 2 they are 0.9866, 0.9658, 0.9237, 0.8916 in 2, 3, 5, 10-D):
// with 3 (and at most 6 increases, a largest population of the same order) 10-D gains (0.8965:
// f19 is solved in 109 of 120 trials against 81, mostly by lambda 810 and 2430, where a factor
// 2 needs 1280), but 2, 3 and 5-D lose (0.9823, 0.9553, 0.9184: f3, f4 and f24 get fewer small
// restarts); with 3 for the large runs and Hansen's draw on the scale of a factor 2 (seeds 1-3),
// 10-D is as with 2 and 2-D loses (0.9820). Nor does the first large run skip 2 lambda_def (a
// sequence 4, 8, 16... lambda_def): 10-D is as before (0.8919) with f16 and f17 faster (aRT at
// 1e-8 over the 120 trials 4.2e4 and 2.2e4 against 5.2e4 and 3.0e4), 5-D gains (0.9285), but 2
// and 3-D lose on f4 and f24 (0.9847, 0.9639). Nor do the large runs start smaller, as NIPOP's
// (Loshchilov 2012) sigma0 / 1.6^k at the k-th (10-D, seed 1: 0.8613; with 1.25 and 1.1, seeds
// 1-3: 0.8968, 0.8932, 0.8883 and 0.8954, 0.8859, 0.8960, each below the default's seed), or
// wider (sigma0 0.3 for the large runs: 0.8737, seed 1; 0.25: 0.8923; 0.15: 0.8893). With
// `max_restarts` = -1 (the default) the restarts go on until the evaluator's budget, target or
// time limit ends the run; otherwise the solver returns after that many restarts (small and
// large ones alike), saying which rule stopped the last run. The shares of this paragraph were
// measured before the coordinate search (below), which now solves f3 and f4 whatever the
// restarts do; with it, a factor 3 is still no better (seeds 1-8: 0.9835, 0.9724, 0.9704,
// 0.9572 against 0.9866, 0.9758, 0.9700, 0.9571; f17 faster, aRT 2.6e4 against 3.0e4, f19
// solved in 100 of 120 trials against 81, f21 slower, 6.9e4 against 4.8e4).
//
// Coordinate search (`coordinate_search`, with restarts; coordinate_search.hpp). After the first
// run, the objective is tested for additive separability, f(x) = g_1(x_1) + ... + g_n(x_n):
// 2 n + 1 evaluations around the first run's best, drawn from a random stream of their own so
// that the restarts draw what they would without the test. If it passes, sweeps of
// one-dimensional global searches along the coordinates start from that best (at most 3 sweeps
// of at most n (101 + 6 * 40) evaluations), and the restarts go on with the best so far. Neither
// counts to a BIPOP regime. This is the line-search part of HCMA (Loshchilov, Schoenauer and
// Sebag 2013), which runs STEP along the coordinates beside its BIPOP-CMA-ES: CMA-ES draws in
// every direction at once and does not see that a separable function with a local minimum per
// period and coordinate (10^n of them) is n one-dimensional problems. Why on: on BBOB (as for
// the restarts above, seeds 1-8) the share solved in 2, 3, 5 and 10-D is 0.9866, 0.9758, 0.9700,
// 0.9571 against 0.9866, 0.9658, 0.9237, 0.8916 without it: the separable Rastrigin (f3) and
// Bueche-Rastrigin (f4) are solved in every trial (10-D aRT at 1e-8 6.0e3 and 6.1e3, against 3
// and 0 of 15 trials solved at 1e6 on seed 1). On a function that fails the test the runs are
// those without it, 2 n + 1 evaluations later (21 in 10-D), unless a test point (the first
// run's best with one or two coordinates drawn anew) is better than that best and changes the
// restarts' best so far (on BBOB's f20 in 5-D, 2 of seed 1's 15 trials); the separable f1, f2
// and f5 are solved by the first run, before the test.
//
// Measured with the defaults (`gfobench solve --budget 100000 --seed S`, S = 1..11, median best,
// worst in parentheses): robot-apr20-case1..3 2.1e-12 (3.8e-10), 2.3e-12 (1.6e-9), 2.5e-12
// (1.2e-7) N; case 4 46.09305941 N, the best known value, in 11 of 11 trials; rosenbrock-10
// 8.4e-16 (1.3e-15); ackley-10 7.9e-14 (1.3e-13); rastrigin-10 0 (0), by the coordinate search
// (without it 6.3e-13, 8 of 11 below 1e-8, the others 1.9e-6, 0.99, 0.99). The robot's cases
// fail the separability test, and their figures are those without the coordinate search. The
// version before WorseThanBest, global_share and the Cholesky factor (budget_ratio 2) had cases
// 1-3 at 1.9e-12 (5.8e-9), 3.0e-12 (7.7e-7), 2.9e-12 (5.6e-8) N, case 4 in 8 of 11 and
// rastrigin-10 at 2.7e-14, 6 of 11 below 1e-8. BBOB's figures with
// the defaults, against pagmo's CMA-ES and BBOB-2009's best: the README's BBOB section.
//
// All randomness comes from two gfo::Rng seeded from the run's seed (the runs', with standard
// normals by Marsaglia's polar method, and the separability test's), the linear algebra is
// Eigen's without threads: the same seed gives the same run, bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <gfo/solvers/random.hpp>
#include <gfo/solvers/solver.hpp>

namespace gfo {

enum class CmaesRestarts { none, ipop, bipop };
inline constexpr EnumName<CmaesRestarts> kCmaesRestarts[] = {
    {CmaesRestarts::none, "none"}, {CmaesRestarts::ipop, "ipop"}, {CmaesRestarts::bipop, "bipop"}};

enum class CmaesBox { penalty, transform };
inline constexpr EnumName<CmaesBox> kCmaesBox[] = {{CmaesBox::penalty, "penalty"},
                                                   {CmaesBox::transform, "transform"}};

struct CmaesOptions {
  CmaesRestarts restarts = CmaesRestarts::bipop;
  long long lambda = 0;              // population of the first run; 0: 4 + floor(3 ln n)
  double sigma0 = 0.2;               // initial step size, as a fraction of every side of the box
  double population_increase = 2.0;  // factor of lambda at each large-population restart
  long long max_increases = 9;       // times lambda grows at most; later restarts keep the size
  long long max_restarts = -1;       // restarts after the first run; -1: until the budget ends
  double tol_fun = 1e-12;            // TolFun: range of recent values (absolute)
  double tol_hist_fun = 1e-12;       // TolHistFun: range of recent best values (absolute)
  double tol_x = 1e-15;              // TolX: standard deviations, relative to sigma0
  double tol_up_sigma = 1e20;        // TolUpSigma: growth of sigma / sigma0 over sqrt(max eig C)
  double max_condition = 1e14;       // ConditionCov: largest condition number of C
  double lazy_gap = 2.0;             // eigendecomposition every max(1, lazy_gap / (n (c1 + cmu)))
  CmaesBox box = CmaesBox::penalty;  // box handling: repair plus adaptive penalty, or transform
  bool active = true;                // active (negative-weight) covariance update
  long long start_points = 0;        // uniform points whose best is a run's mean; 0: lambda
  double budget_ratio = 3.0;         // BIPOP: budget of the regime that found the best, per other
  double global_share = 0.5;         // BIPOP: small runs at the default lambda and sigma0
  double tol_worse = 0.01;           // WorseThanBest: recent range per distance above earlier best
  bool coordinate_search = true;     // after the first run: separability test, coordinate sweep

  // Names, rules and meanings of the fields (options.hpp).
  static const OptionTable<CmaesOptions>& table();
  bool operator==(const CmaesOptions&) const = default;
};

class Cmaes final : public Solver {
 public:
  static constexpr SolverLabel kLabel = {"cmaes", "evolution-strategy",
                                         "CMA-ES (Hansen's tutorial) with BIPOP or IPOP restarts"};
  using Options = CmaesOptions;
  explicit Cmaes(const Options& options = {});
  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override;
  // The first run's working set is capped: its n x n matrices (C, B, B D, the eigensolver's two
  // and C's Cholesky factor) and the lambda x n samples.
  std::optional<std::string> precheck(std::size_t dimension) const override;

 private:
  Options options_;
};

// The parts of the method, exposed so that tests can check them one by one.
namespace cmaes {

// The strategy parameters of the tutorial's Table 1 for dimension n and population lambda.
struct Parameters {
  std::size_t n = 0;
  std::size_t lambda = 0;
  std::size_t mu = 0;
  std::vector<double> weights;  // w_1 >= ... >= w_mu > 0, summing to one
  // w_{mu+1} >= ... >= w_lambda, <= 0: the tutorial's negative weights (eq. 53) for the active
  // update, scaled to min(alpha_mu^-, alpha_mueff^-, alpha_posdef^-) in sum of magnitudes.
  std::vector<double> negative_weights;
  double mueff = 0.0;  // (sum w_i)^2 / sum w_i^2
  double c_sigma = 0.0;
  double d_sigma = 0.0;
  double c_c = 0.0;
  double c_1 = 0.0;
  double c_mu = 0.0;
  double chi_n = 0.0;              // E||N(0, I)|| ~ sqrt(n) (1 - 1 / (4 n) + 1 / (21 n^2))
  std::size_t eigen_gap = 1;       // generations between eigendecompositions
  std::size_t history_length = 0;  // 10 + ceil(30 n / lambda): TolHistFun's generations
};

// lambda = 0 takes the default 4 + floor(3 ln n). Requires n >= 1 and lambda >= 2 when given.
// The eigendecomposition comes every max(1, floor(lazy_gap / (n (c_1 + c_mu)))) generations.
Parameters make_parameters(std::size_t n, std::size_t lambda, double lazy_gap);

inline constexpr double kBoundMargin = 0.05;  // a of the transformation, in box widths

// BIPOP's choice of the next run's regime (Hansen 2009 with NBIPOP's budget rule, see the header):
// true for the small one. `small_budget` and `large_budget` are the evaluations spent so far in
// each, `best_from_large` whether the best value so far came from a large-population run.
bool bipop_small_next(std::uint64_t small_budget, std::uint64_t large_budget, bool best_from_large,
                      double budget_ratio);

// A small-population run of BIPOP (see the header): with probability global_share the default
// lambda and sigma0; otherwise Hansen 2009's lambda = floor(lambda_default (lambda_large /
// lambda_default)^(U^2)), at least lambda_default, and sigma = sigma0 10^(-2 U').
struct SmallRun {
  std::size_t lambda = 0;
  double sigma = 0.0;
};
SmallRun draw_small_run(Rng& rng, std::size_t lambda_default, std::size_t lambda_large,
                        double sigma0, double global_share);

// WorseThanBest (see the header): whether a run whose lowest recent value is run_low, with
// `range` the span of its recent values, has settled at least 1 / tol_worse times that span
// above earlier_best, the best value of the earlier runs.
bool worse_than_best(double run_low, double range, double earlier_best, double tol_worse);

// T(y) of the header comment: in [0, 1] for every finite y.
double to_unit_box(double y);
// A y with T(y) = u, for u in [0, 1] (the one in [-a, 1 + a]).
double from_unit_box(double u);

}  // namespace cmaes

}  // namespace gfo
