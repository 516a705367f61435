#include <gfo/solvers/cmaes.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <gfo/common/format.hpp>
#include <gfo/solvers/coordinate_search.hpp>
#include <gfo/solvers/random.hpp>

namespace gfo {

const OptionTable<CmaesOptions>& CmaesOptions::table() {
  static const OptionTable<CmaesOptions> table = [] {
    OptionTable<CmaesOptions> t{std::string(Cmaes::kLabel.id)};
    using O = CmaesOptions;
    t.option(&O::restarts, "restarts", kCmaesRestarts,
             "none, ipop (growing population) or bipop (large and small populations)");
    t.option(&O::lambda, "lambda", "population of the first run; 0: 4 + floor(3 ln n)").at_least(0);
    t.check("lambda", "not 1", [](const O& o) { return o.lambda != 1; });
    t.option(&O::sigma0, "sigma0", "initial step size, as a fraction of every side of the box")
        .above(0.0)
        .at_most(1e6);
    t.option(&O::population_increase, "population_increase",
             "factor of lambda at each large-population restart")
        .range(1.0, 1e3);
    t.option(&O::max_increases, "max_increases",
             "times lambda grows at most; later restarts keep the size")
        .at_least(0);
    t.option(&O::max_restarts, "max_restarts",
             "restarts after the first run; -1: until the budget ends")
        .at_least(-1);
    t.option(&O::tol_fun, "tol_fun", "TolFun: range of recent values").at_least(0.0);
    t.option(&O::tol_hist_fun, "tol_hist_fun", "TolHistFun: range of recent bests").at_least(0.0);
    t.option(&O::tol_x, "tol_x", "TolX: standard deviations, relative to sigma0").at_least(0.0);
    t.option(&O::tol_up_sigma, "tol_up_sigma", "TolUpSigma: growth of sigma").at_least(0.0);
    t.option(&O::max_condition, "max_condition", "ConditionCov: condition of C").at_least(1.0);
    t.option(&O::lazy_gap, "lazy_gap",
             "eigendecomposition every max(1, lazy_gap / (n (c1 + cmu))) generations")
        .range(0.0, 1e3);
    t.option(&O::box, "box", kCmaesBox,
             "penalty (evaluate the nearest point of the box, rank with a penalty) or transform "
             "(pycma's periodic linear-quadratic map onto the box)");
    t.option(&O::active, "active", "active covariance update (negative weights)");
    t.option(&O::start_points, "start_points",
             "uniform points evaluated for a run's first mean, the best taken; 0: lambda, "
             "1: one point, not evaluated")
        .at_least(0);
    t.option(&O::budget_ratio, "budget_ratio",
             "BIPOP: budget of the regime that found the best value, per the other's (1: Hansen "
             "2009)")
        .range(1.0, 100.0);
    t.option(&O::global_share, "global_share",
             "BIPOP: share of the small-population runs that start at the default lambda and "
             "sigma0")
        .range(0.0, 1.0);
    t.option(&O::tol_worse, "tol_worse",
             "WorseThanBest: a restart's range of recent values, per its distance above the best "
             "of the earlier runs")
        .range(0.0, 1.0);
    t.option(&O::coordinate_search, "coordinate_search",
             "with restarts, after the first run: a test of additive separability (2 n + 1 "
             "evaluations) and, if it passes, sweeps of one-dimensional global searches along "
             "the coordinates");
    return t;
  }();
  return table;
}

namespace cmaes {

Parameters make_parameters(std::size_t n, std::size_t lambda, double lazy_gap) {
  Parameters p;
  const auto nd = static_cast<double>(n);
  p.n = n;
  p.lambda = lambda > 0 ? lambda : 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(nd)));
  p.mu = p.lambda / 2;
  const double half = (static_cast<double>(p.lambda) + 1.0) / 2.0;
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t i = 1; i <= p.mu; ++i) {  // eq. (49), the positive weights
    p.weights.push_back(std::log(half) - std::log(static_cast<double>(i)));
    sum += p.weights.back();
  }
  for (double& w : p.weights) {
    w /= sum;
    sum_squares += w * w;
  }
  p.mueff = 1.0 / sum_squares;
  p.c_sigma = (p.mueff + 2.0) / (nd + p.mueff + 5.0);
  p.d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((p.mueff - 1.0) / (nd + 1.0)) - 1.0) + p.c_sigma;
  p.c_c = (4.0 + p.mueff / nd) / (nd + 4.0 + 2.0 * p.mueff / nd);
  p.c_1 = 2.0 / ((nd + 1.3) * (nd + 1.3) + p.mueff);
  p.c_mu = std::min(1.0 - p.c_1, 2.0 * (0.25 + p.mueff + 1.0 / p.mueff - 2.0) /
                                     ((nd + 2.0) * (nd + 2.0) + p.mueff));
  // The tutorial's negative weights (eqs. 50-53): w'_i for i > mu, scaled so that their magnitudes
  // sum to min(alpha_mu^-, alpha_mueff^-, alpha_posdef^-).
  double negative_sum = 0.0, negative_squares = 0.0;
  for (std::size_t i = p.mu + 1; i <= p.lambda; ++i) {
    p.negative_weights.push_back(std::log(half) - std::log(static_cast<double>(i)));
    negative_sum += p.negative_weights.back();
    negative_squares += p.negative_weights.back() * p.negative_weights.back();
  }
  if (negative_sum < 0.0) {
    const double mueff_minus = negative_sum * negative_sum / negative_squares;
    const double alpha_mu = 1.0 + p.c_1 / p.c_mu;
    const double alpha_mueff = 1.0 + 2.0 * mueff_minus / (p.mueff + 2.0);
    const double alpha_posdef = (1.0 - p.c_1 - p.c_mu) / (nd * p.c_mu);
    const double scale = std::min({alpha_mu, alpha_mueff, alpha_posdef}) / -negative_sum;
    for (double& w : p.negative_weights)
      w *= scale;
  }
  p.chi_n = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));
  p.eigen_gap =
      static_cast<std::size_t>(std::max(1.0, std::floor(lazy_gap / (nd * (p.c_1 + p.c_mu)))));
  p.history_length =
      10 + static_cast<std::size_t>(std::ceil(30.0 * nd / static_cast<double>(p.lambda)));
  return p;
}

bool bipop_small_next(std::uint64_t small_budget, std::uint64_t large_budget, bool best_from_large,
                      double budget_ratio) {
  const double small = static_cast<double>(small_budget), large = static_cast<double>(large_budget);
  return best_from_large ? budget_ratio * small < large : small < budget_ratio * large;
}

SmallRun draw_small_run(Rng& rng, std::size_t lambda_default, std::size_t lambda_large,
                        double sigma0, double global_share) {
  // Both uniforms are drawn whatever the share, and the share's own only when it is positive, so
  // that global_share = 0 draws the numbers Hansen 2009's rule alone would.
  const double u = rng.uniform(), u_sigma = rng.uniform();
  if (global_share > 0.0 && rng.uniform() < global_share) return {lambda_default, sigma0};
  const double ratio = double(lambda_large) / double(lambda_default);
  const auto lambda =
      static_cast<std::size_t>(std::floor(double(lambda_default) * std::pow(ratio, u * u)));
  return {std::max(lambda_default, lambda), sigma0 * std::pow(10.0, -2.0 * u_sigma)};
}

bool worse_than_best(double run_low, double range, double earlier_best, double tol_worse) {
  return run_low > earlier_best && range < tol_worse * (run_low - earlier_best);
}

namespace {
constexpr double kA = kBoundMargin;
constexpr double kPeriod = 2.0 * (1.0 + 2.0 * kA);
constexpr double kPeriodStart = -2.0 * kA - 0.5;  // pycma's start of the period
}  // namespace

double to_unit_box(double y) {
  if (y < kPeriodStart || y > kPeriodStart + kPeriod) {  // shift by whole periods; fmod is exact
    y = std::fmod(y - kPeriodStart, kPeriod);
    if (y < 0.0) y += kPeriod;
    y += kPeriodStart;
  }
  if (y > 1.0 + kA) y = 2.0 * (1.0 + kA) - y;  // mirror into [-a, 1 + a]
  if (y < -kA) y = -2.0 * kA - y;
  double u;
  if (y < kA)
    u = (y + kA) * (y + kA) / (4.0 * kA);
  else if (y <= 1.0 - kA)
    u = y;
  else
    u = 1.0 - (y - 1.0 - kA) * (y - 1.0 - kA) / (4.0 * kA);
  return std::clamp(u, 0.0, 1.0);
}

double from_unit_box(double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (u < kA) return -kA + 2.0 * std::sqrt(kA * u);
  if (u <= 1.0 - kA) return u;
  return 1.0 + kA - 2.0 * std::sqrt(kA * (1.0 - u));
}

}  // namespace cmaes

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Standard normal variates from the run's Rng: Marsaglia's polar method, both values used.
class NormalSampler {
 public:
  double operator()(Rng& rng) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * rng.uniform() - 1.0;
      v = 2.0 * rng.uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    has_spare_ = true;
    return u * factor;
  }

 private:
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The median of values[first .. first + 19]: the mean of the 10th and 11th smallest.
double median_of_20(const std::deque<double>& values, std::size_t first) {
  std::array<double, 20> a;
  std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(first), 20, a.begin());
  std::nth_element(a.begin(), a.begin() + 10, a.end());
  const double upper = a[10];
  return 0.5 * (*std::max_element(a.begin(), a.begin() + 10) + upper);
}

// One run of CMA-ES from a given mean, step size and population, until a stop rule fires.
class Run {
 public:
  Run(const CmaesOptions& options, Evaluator& evaluator, std::size_t lambda, Rng& rng,
      NormalSampler& normal)
      : options_(options),
        evaluator_(evaluator),
        p_(cmaes::make_parameters(evaluator.dimension(), lambda, options.lazy_gap)),
        n_(p_.n),
        negative_terms_(options.active &&
                        std::any_of(p_.negative_weights.begin(), p_.negative_weights.end(),
                                    [](double w) { return w != 0.0; })),
        rng_(rng),
        normal_(normal),
        mean_(n_),
        ps_(VectorXd::Zero(n_)),
        pc_(VectorXd::Zero(n_)),
        c_(MatrixXd::Identity(n_, n_)),
        b_(MatrixXd::Identity(n_, n_)),
        d_(VectorXd::Ones(n_)),
        bd_(MatrixXd::Identity(n_, n_)),
        z_(n_, p_.lambda),
        y_(n_, p_.lambda),
        selected_(n_, p_.lambda),
        eigen_(n_),
        points_(p_.lambda * n_),
        values_(p_.lambda),
        order_(p_.lambda),
        ranked_(p_.lambda),
        excess_(p_.lambda * n_, 0.0),
        gamma_(n_, 0.0) {
    for (std::size_t j = 0; j < n_; ++j) {
      lower_.push_back(evaluator.lower()[j]);
      width_.push_back(evaluator.upper()[j] - evaluator.lower()[j]);
    }
  }

  // The rule that stopped the run. `sigma` is the initial step size (scaled units); a positive
  // max_evaluations stops the run once it has used that many; `earlier_best` is the best value of
  // the earlier runs (infinity for the first), for WorseThanBest. Lets StopRequested pass.
  std::string_view minimize(double sigma, std::uint64_t max_evaluations, double earlier_best) {
    earlier_best_ = earlier_best;
    sigma_ = sigma_start_ = sigma;
    const std::uint64_t first_evaluation = evaluator_.evaluations();
    start();
    for (;;) {
      if (since_eigen_ >= p_.eigen_gap && !decompose()) return "ConditionCov";
      if (!sample()) return "TolUpSigma";
      evaluator_.evaluate_batch(points_, values_);
      update();
      if (evaluator_.shows_state()) show_state();
      if (const std::string_view rule = stop_rule(); !rule.empty()) return rule;
      if (max_evaluations > 0 && evaluator_.evaluations() - first_evaluation >= max_evaluations)
        return "SmallBudget";
    }
  }

 private:
  bool penalty() const { return options_.box == CmaesBox::penalty; }

  // The first mean: the best of start_points uniform points of the box (pagmo's start, and
  // Hansen 2009's uniform initial mean when there is one), in the genotype's coordinates.
  void start() {
    const std::size_t count =
        options_.start_points == 0 ? p_.lambda : static_cast<std::size_t>(options_.start_points);
    std::vector<double> units(count * n_), points(count * n_), values(count);
    for (std::size_t k = 0; k < count; ++k)
      for (std::size_t j = 0; j < n_; ++j) {
        units[k * n_ + j] = rng_.uniform();
        points[k * n_ + j] = std::clamp(lower_[j] + width_[j] * units[k * n_ + j],
                                        evaluator_.lower()[j], evaluator_.upper()[j]);
      }
    std::size_t best = 0;
    if (count > 1) {
      evaluator_.evaluate_batch(points, values);
      for (std::size_t k = 1; k < count; ++k)
        if (values[k] < values[best] || (std::isnan(values[best]) && !std::isnan(values[k])))
          best = k;
    }
    for (std::size_t j = 0; j < n_; ++j) {
      const double u = units[best * n_ + j];
      mean_(static_cast<Eigen::Index>(j)) = penalty() ? u : cmaes::from_unit_box(u);
    }
  }

  // The distribution as the problem's coordinates see it (x = lower + width * genotype).
  void show_state() const {
    SolverState state;
    state.kind = "gaussian";
    state.note = penalty() ? "mean and covariance of the samples; a sample outside the box is "
                             "evaluated at its nearest point of the box; sigma in box widths"
                           : "mean and covariance of the genotype, mapped onto the box by pycma's "
                             "periodic transformation; sigma in box widths";
    state.sigma = sigma_;
    state.mean.resize(n_);
    state.covariance.resize(n_ * n_);
    for (std::size_t i = 0; i < n_; ++i) {
      state.mean[i] = lower_[i] + width_[i] * mean_(static_cast<Eigen::Index>(i));
      for (std::size_t j = 0; j <= i; ++j) {
        const double c = sigma_ * sigma_ * width_[i] * width_[j] *
                         c_(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        state.covariance[i * n_ + j] = state.covariance[j * n_ + i] = c;
      }
    }
    evaluator_.show_state(std::move(state));
  }

  // B, D and B D from C; false when C is no longer well conditioned (ConditionCov).
  bool decompose() {
    eigen_.compute(c_);  // reads the lower triangle, the one the updates keep
    since_eigen_ = 0;
    const VectorXd& eigenvalues = eigen_.eigenvalues();  // ascending
    if (!(eigenvalues(0) > 0.0) ||
        !(eigenvalues(eigenvalues.size() - 1) <= options_.max_condition * eigenvalues(0)))
      return false;
    b_ = eigen_.eigenvectors();
    d_ = eigenvalues.cwiseSqrt();
    bd_.noalias() = b_ * d_.asDiagonal();
    return true;
  }

  // Draws the generation and maps it to the box; false if a point is not finite.
  bool sample() {
    for (Eigen::Index k = 0; k < z_.cols(); ++k)
      for (Eigen::Index j = 0; j < z_.rows(); ++j)
        z_(j, k) = normal_(rng_);
    // y_k = B D z_k as column operations, each element summed in the order of j: no blocking
    // that depends on the CPU's caches (as Eigen's matrix product has), same bits everywhere.
    y_.setZero();
    for (Eigen::Index k = 0; k < y_.cols(); ++k)
      for (Eigen::Index j = 0; j < bd_.cols(); ++j)
        y_.col(k) += z_(j, k) * bd_.col(j);
    for (std::size_t k = 0; k < p_.lambda; ++k)
      for (std::size_t j = 0; j < n_; ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        const double genotype = mean_(jj) + sigma_ * y_(jj, static_cast<Eigen::Index>(k));
        if (!std::isfinite(genotype)) return false;
        if (penalty()) {  // the nearest point of the box; the distance is penalised in update()
          const double u = std::clamp(genotype, 0.0, 1.0);
          excess_[k * n_ + j] = (genotype - u) * (genotype - u);
          points_[k * n_ + j] =
              std::clamp(lower_[j] + width_[j] * u, evaluator_.lower()[j], evaluator_.upper()[j]);
          continue;
        }
        // T is the identity away from the bounds: no call there.
        const bool inner = genotype >= cmaes::kBoundMargin && genotype <= 1.0 - cmaes::kBoundMargin;
        const double u = inner ? genotype : cmaes::to_unit_box(genotype);
        // lower + width * u, inside the box whatever the rounding.
        points_[k * n_ + j] =
            std::clamp(lower_[j] + width_[j] * u, evaluator_.lower()[j], evaluator_.upper()[j]);
      }
    return true;
  }

  // The tutorial's update of m, p_sigma, p_c, C and sigma from the evaluated generation.
  void update() {
    for (double& v : values_)
      if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
    if (penalty()) add_penalty();
    // Ranked by value, ties by index; sorted as contiguous pairs, which is faster for large lambda.
    for (std::size_t k = 0; k < p_.lambda; ++k)
      ranked_[k] = {values_[k], k};
    std::sort(ranked_.begin(), ranked_.end());
    for (std::size_t k = 0; k < p_.lambda; ++k)
      order_[k] = ranked_[k].second;
    VectorXd yw = VectorXd::Zero(static_cast<Eigen::Index>(n_));
    VectorXd zw = VectorXd::Zero(static_cast<Eigen::Index>(n_));
    // The rank-mu terms c_mu w_i° y_i: w_i for the mu best, and with the active update the
    // negative w_i n / ||C^-1/2 y_i||^2 (= n / ||z_i||^2) for the others (the tutorial's eq. 46).
    double weight_sum = 0.0;
    Eigen::Index terms = 0;
    for (std::size_t i = 0; i < p_.mu; ++i) {
      const auto k = static_cast<Eigen::Index>(order_[i]);
      yw += p_.weights[i] * y_.col(k);
      zw += p_.weights[i] * z_.col(k);
      coefficients_[static_cast<std::size_t>(terms)] = p_.c_mu * p_.weights[i];
      selected_.col(terms++) = y_.col(k);
      weight_sum += p_.weights[i];
    }
    // ||C^-1/2 y||^2 is ||z||^2 while B and D are those of the current C; after a postponed
    // decomposition it comes from a Cholesky factor of the current C (see factorize()).
    if (negative_terms_) {
      const bool factorized = since_eigen_ > 0 && factorize();
      for (std::size_t i = p_.mu; i < p_.lambda; ++i) {
        const double w = p_.negative_weights[i - p_.mu];
        if (w == 0.0) continue;
        const auto k = static_cast<Eigen::Index>(order_[i]);
        const double norm_squared =
            factorized ? mahalanobis_squared(y_.col(k)) : z_.col(k).squaredNorm();
        coefficients_[static_cast<std::size_t>(terms)] = p_.c_mu * w * double(n_) / norm_squared;
        selected_.col(terms++) = y_.col(k);
        weight_sum += w;
      }
    }
    mean_ += sigma_ * yw;  // eqs. (41)-(42), c_m = 1
    const double cs = p_.c_sigma, cc = p_.c_c;
    ps_ = (1.0 - cs) * ps_ + std::sqrt(cs * (2.0 - cs) * p_.mueff) * (b_ * zw);  // eq. (43)
    ++generation_;
    ++since_eigen_;
    const double ps_norm = ps_.norm();
    const double ps_bias = std::sqrt(1.0 - std::pow(1.0 - cs, 2.0 * double(generation_)));
    const bool hsig = ps_norm / ps_bias < (1.4 + 2.0 / (double(n_) + 1.0)) * p_.chi_n;
    pc_ = (1.0 - cc) * pc_;  // eq. (45)
    if (hsig) pc_ += std::sqrt(cc * (2.0 - cc) * p_.mueff) * yw;
    // eq. (47) with the weights summing to one; the upper triangle of C is never read.
    const double keep =
        1.0 - p_.c_1 - p_.c_mu * weight_sum + (hsig ? 0.0 : p_.c_1 * cc * (2.0 - cc));
    // Column by column of the lower triangle, each element in a fixed order (see sample()).
    const Eigen::Index n = c_.rows();
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::Index m = n - j;
      auto column = c_.col(j).tail(m);
      column = keep * column + (p_.c_1 * pc_(j)) * pc_.tail(m);
      for (Eigen::Index i = 0; i < terms; ++i)
        column += (coefficients_[static_cast<std::size_t>(i)] * selected_(j, i)) *
                  selected_.col(i).tail(m);
    }
    sigma_ *= std::exp(cs / p_.d_sigma * (ps_norm / p_.chi_n - 1.0));  // eq. (44)
    // Flat fitness: the tutorial's purecmaes.m widens the distribution.
    const std::size_t flat = static_cast<std::size_t>(std::ceil(0.7 * double(p_.lambda))) - 1;
    if (values_[order_[0]] == values_[order_[flat]]) sigma_ *= std::exp(0.2 + cs / p_.d_sigma);
    if (penalty()) adapt_penalty();
  }

  // The lower Cholesky factor L of C (L L^T = C) into chol_, column by column in a fixed order
  // (no blocking that depends on the CPU, see sample()); false if C is not positive definite.
  // It gives the active update ||C^-1/2 y||^2 of the current C between decompositions (the
  // header says why that matters).
  bool factorize() {
    const Eigen::Index n = c_.rows();
    chol_.setZero(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      double diagonal = c_(j, j);
      for (Eigen::Index k = 0; k < j; ++k)
        diagonal -= chol_(j, k) * chol_(j, k);
      if (!(diagonal > 0.0)) return false;
      chol_(j, j) = std::sqrt(diagonal);
      for (Eigen::Index i = j + 1; i < n; ++i) {
        double sum = c_(i, j);
        for (Eigen::Index k = 0; k < j; ++k)
          sum -= chol_(i, k) * chol_(j, k);
        chol_(i, j) = sum / chol_(j, j);
      }
    }
    return true;
  }

  // y^T C^-1 y = ||L^-1 y||^2 by forward substitution with the factor of factorize().
  double mahalanobis_squared(const Eigen::Ref<const VectorXd>& y) {
    const Eigen::Index n = chol_.rows();
    double sum_squares = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      double v = y(i);
      for (Eigen::Index k = 0; k < i; ++k)
        v -= chol_(i, k) * solved_(k);
      solved_(i) = v / chol_(i, i);
      sum_squares += solved_(i) * solved_(i);
    }
    return sum_squares;
  }

  // The box penalty of Hansen et al. 2009 (IEEE TEC 13(1), "A method for handling uncertainty in
  // evolutionary optimization...", Section IV-B, as pycma's BoundPenalty does it): a sample's
  // value becomes f(nearest point of the box) + sum_j gamma_j (y_j - clamp(y_j))^2 / n. The
  // weights start at 2 dfit, dfit the median of the recent interquartile ranges of the values
  // divided by the mean variance sigma^2 C_jj (a value difference per squared step).
  void add_penalty() {
    double variance = 0.0;
    for (Eigen::Index j = 0; j < c_.rows(); ++j)
      variance += sigma_ * sigma_ * c_(j, j);
    variance /= double(n_);
    std::vector<double> sorted(values_);
    std::sort(sorted.begin(), sorted.end());
    const std::size_t l = 1 + sorted.size();
    const double range =
        (sorted[3 * l / 4 - (3 * l / 4 >= sorted.size() ? 1 : 0)] - sorted[l / 4]) / variance;
    if (std::isfinite(range) && range > 0.0)
      ranges_.push_front(range);
    else if (range == std::numeric_limits<double>::infinity() && ranges_.size() > 1)
      ranges_.push_front(*std::max_element(ranges_.begin(), ranges_.end()));
    if (double(ranges_.size()) > 20.0 + 3.0 * double(n_) / double(p_.lambda)) ranges_.pop_back();
    if (ranges_.empty()) return;
    std::vector<double> history(ranges_.begin(), ranges_.end());
    std::nth_element(history.begin(), history.begin() + history.size() / 2, history.end());
    dfit_ = history[history.size() / 2];
    if (history.size() % 2 == 0) {
      const double below = *std::max_element(history.begin(), history.begin() + history.size() / 2);
      dfit_ = 0.5 * (dfit_ + below);
    }
    if (!penalty_started_) {
      std::fill(gamma_.begin(), gamma_.end(), 2.0 * dfit_);
      penalty_started_ = true;
    }
    for (std::size_t k = 0; k < p_.lambda; ++k) {
      double sum = 0.0;
      for (std::size_t j = 0; j < n_; ++j)
        sum += gamma_[j] * excess_[k * n_ + j];
      if (sum > 0.0) values_[k] += sum / double(n_);
    }
  }

  // The weights grow on a coordinate whose mean lies outside the box by more than
  // 3 max(1, sqrt(n) / mueff) standard deviations, and all shrink back towards 5 dfit.
  void adapt_penalty() {
    if (!penalty_started_) return;
    const double damp = std::min(1.0, p_.mueff / 10.0 / double(n_));
    const double limit = 3.0 * std::max(1.0, std::sqrt(double(n_)) / p_.mueff);
    for (std::size_t j = 0; j < n_; ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      const double m = mean_(jj);
      const double outside =
          std::abs(m - std::clamp(m, 0.0, 1.0)) / (sigma_ * std::sqrt(c_(jj, jj)));
      const double excess = outside - limit;
      if (excess > 0.0) gamma_[j] *= std::exp(damp * std::tanh(excess / 3.0) / 2.0);
      if (gamma_[j] > 5.0 * dfit_) gamma_[j] *= std::exp(-damp / 3.0);
    }
  }

  // The first stop rule (see the header) that fires after this generation, or "".
  std::string_view stop_rule() {
    const double best = values_[order_.front()];
    const double worst = values_[order_.back()];
    recent_best_.push_back(best);
    if (recent_best_.size() > p_.history_length) recent_best_.pop_front();
    const auto [low, high] = std::minmax_element(recent_best_.begin(), recent_best_.end());
    if (generation_ >= p_.history_length && *high - *low < options_.tol_hist_fun)
      return "TolHistFun";
    const double low_value = std::min(*low, best), range = std::max(*high, worst) - low_value;
    if (range < options_.tol_fun) return "TolFun";
    if (generation_ >= p_.history_length &&
        cmaes::worse_than_best(low_value, range, earlier_best_, options_.tol_worse))
      return "WorseThanBest";

    const double tol_x = options_.tol_x * options_.sigma0;
    bool small_x = true, coordinate_without_effect = false;
    for (Eigen::Index j = 0; j < c_.rows(); ++j) {
      const double deviation = sigma_ * std::sqrt(c_(j, j));
      small_x = small_x && deviation < tol_x && sigma_ * std::abs(pc_(j)) < tol_x;
      coordinate_without_effect =
          coordinate_without_effect || mean_(j) + 0.2 * deviation == mean_(j);
    }
    if (small_x) return "TolX";
    const auto axis = static_cast<Eigen::Index>(generation_ % n_);
    if (((0.1 * sigma_ * d_(axis)) * b_.col(axis) + mean_).cwiseEqual(mean_).all())
      return "NoEffectAxis";
    if (coordinate_without_effect) return "NoEffectCoord";
    if (stagnated(best)) return "Stagnation";
    if (!(sigma_ / sigma_start_ <= options_.tol_up_sigma * d_.maxCoeff())) return "TolUpSigma";
    return {};
  }

  // Hansen 2009's Stagnation rule on the histories of the best and median values.
  bool stagnated(double best) {
    constexpr std::size_t kMaxWindow = 20000;
    const double median =
        0.5 * (values_[order_[(p_.lambda - 1) / 2]] + values_[order_[p_.lambda / 2]]);
    best_history_.push_back(best);
    median_history_.push_back(median);
    if (best_history_.size() > kMaxWindow) {
      best_history_.pop_front();
      median_history_.pop_front();
    }
    const std::size_t least =
        120 + static_cast<std::size_t>(std::ceil(30.0 * double(n_) / double(p_.lambda)));
    const auto fifth = static_cast<std::size_t>(std::ceil(0.2 * double(generation_)));
    const std::size_t window = std::min(std::max(fifth, least), kMaxWindow);
    if (generation_ < window) return false;
    const std::size_t oldest = best_history_.size() - window, newest = best_history_.size() - 20;
    return median_of_20(best_history_, newest) >= median_of_20(best_history_, oldest) &&
           median_of_20(median_history_, newest) >= median_of_20(median_history_, oldest);
  }

  const CmaesOptions& options_;
  Evaluator& evaluator_;
  const cmaes::Parameters p_;
  const std::size_t n_;
  // Whether the active update has a nonzero negative weight (none when its bound is zero, as
  // for populations large enough that c_1 + c_mu reaches 1).
  const bool negative_terms_;
  Rng& rng_;
  NormalSampler& normal_;
  std::vector<double> lower_, width_;
  double sigma_ = 0.0, sigma_start_ = 0.0;
  double earlier_best_ = std::numeric_limits<double>::infinity();
  VectorXd mean_, ps_, pc_;
  MatrixXd c_, b_;
  VectorXd d_;
  MatrixXd bd_, z_, y_, selected_;
  MatrixXd chol_;  // the Cholesky factor of C after a postponed decomposition (factorize())
  VectorXd solved_ = VectorXd(n_);  // L^-1 y in mahalanobis_squared()
  Eigen::SelfAdjointEigenSolver<MatrixXd> eigen_;
  std::size_t generation_ = 0, since_eigen_ = 0;
  std::vector<double> points_, values_;
  std::vector<std::size_t> order_;
  std::vector<std::pair<double, std::size_t>> ranked_;
  std::vector<double> coefficients_ = std::vector<double>(p_.lambda);
  std::vector<double> excess_, gamma_;  // squared distances to the box per sample; penalty weights
  std::deque<double> ranges_;           // the penalty's recent normalised interquartile ranges
  double dfit_ = 0.0;
  bool penalty_started_ = false;
  std::deque<double> recent_best_, best_history_, median_history_;
};

}  // namespace

Cmaes::Cmaes(const Options& options)
    : Solver(std::string(kLabel.id), checked_options_map(options)), options_(options) {}

std::optional<std::string> Cmaes::precheck(std::size_t dimension) const {
  const double n = static_cast<double>(dimension);
  const double lambda = static_cast<double>(
      cmaes::make_parameters(dimension, static_cast<std::size_t>(options_.lambda),
                             options_.lazy_gap)
          .lambda);
  const double bytes = 8.0 * (6 * n * n + 3 * lambda * n);
  return memory_precheck(id(), "the dimension",
                         std::to_string(dimension) + " (lambda " + format_real(lambda) + ")",
                         bytes);
}

std::string Cmaes::minimize(Evaluator& evaluator, std::uint64_t seed) const {
  Rng rng(seed);
  NormalSampler normal;
  const std::size_t n = evaluator.dimension();
  const std::size_t lambda_default =
      cmaes::make_parameters(n, static_cast<std::size_t>(options_.lambda), options_.lazy_gap)
          .lambda;
  const auto grown = [&](long long times) {
    const double factor = std::pow(options_.population_increase,
                                   static_cast<double>(std::min(times, options_.max_increases)));
    return static_cast<std::size_t>(std::floor(double(lambda_default) * factor));
  };
  std::uint64_t small_budget = 0, large_budget = 0;  // evaluations spent in BIPOP's regimes
  long long large_runs = 0;
  bool best_from_large = false;  // whether the best value so far came from a large-population run
  for (long long restart = 0;; ++restart) {
    std::size_t lambda = lambda_default;
    double sigma = options_.sigma0;
    std::uint64_t max_evaluations = 0;
    bool small = true;  // BIPOP: the first run counts to the small regime
    if (restart > 0 && options_.restarts == CmaesRestarts::ipop) {
      lambda = grown(restart);
    } else if (restart > 0 && options_.restarts == CmaesRestarts::bipop) {
      if (cmaes::bipop_small_next(small_budget, large_budget, best_from_large,
                                  options_.budget_ratio)) {
        const cmaes::SmallRun small_run = cmaes::draw_small_run(
            rng, lambda_default, grown(large_runs), options_.sigma0, options_.global_share);
        lambda = small_run.lambda;
        sigma = small_run.sigma;
        max_evaluations = std::max<std::uint64_t>(1, large_budget / 2);
      } else {
        small = false;
        lambda = grown(++large_runs);
      }
    }
    const std::uint64_t before = evaluator.evaluations();
    const double best_before =
        evaluator.has_best() ? evaluator.best_f() : std::numeric_limits<double>::infinity();
    Run run(options_, evaluator, lambda, rng, normal);
    const std::string_view rule = run.minimize(sigma, max_evaluations, best_before);
    (small ? small_budget : large_budget) += evaluator.evaluations() - before;
    if (evaluator.has_best() && evaluator.best_f() < best_before) best_from_large = !small;
    if (options_.restarts == CmaesRestarts::none)
      return "stopped by " + std::string(rule) + " (no restarts)";
    if (options_.max_restarts >= 0 && restart == options_.max_restarts)
      return "stopped after " + std::to_string(restart) + " restarts; the last run by " +
             std::string(rule);
    // Its own random stream, so that the restarts draw as they would without it; its
    // evaluations count to neither BIPOP regime.
    if (restart == 0 && options_.coordinate_search && evaluator.has_best()) {
      Rng test_rng(derive_seed(seed, "coordinate_search"));
      std::vector<double> x = evaluator.best_x();
      const double value = evaluator.best_f();
      if (coordinate_search::additively_separable(evaluator, x, test_rng))
        coordinate_search::search(evaluator, x, value);
    }
  }
}

}  // namespace gfo
