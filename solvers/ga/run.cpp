// The ga's run loop (docs/solvers/ga.md): the population, one generation, the frame updates and
// the restarts, put together from the coding, the operators, the archive and the restart policy.
#include <gfo/solvers/ga.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "solvers/ga/archive.hpp"
#include "solvers/ga/coding.hpp"
#include "solvers/ga/frame.hpp"
#include "solvers/ga/operators.hpp"
#include "solvers/ga/restart.hpp"

namespace gfo {

namespace {

// A population stored row by row: codes and decoded designs (population x dimension) and values.
struct Population {
  Population(std::size_t size, std::size_t dimension)
      : codes(size * dimension), x(size * dimension), values(size) {}
  std::vector<std::uint64_t> codes;
  std::vector<double> x;
  std::vector<double> values;
};

// The state of one run; lives on minimize()'s stack.
class Run {
 public:
  Run(const GaOptions& options, Evaluator& evaluator, std::uint64_t seed)
      : options_(options),
        evaluator_(evaluator),
        rng_(seed),
        mutation_(options.mutation_probability),
        n_(evaluator.dimension()),
        size_(static_cast<std::size_t>(options.population)),
        elites_(static_cast<std::size_t>(options.elites)),
        box_lower_(evaluator.lower()),
        box_upper_(evaluator.upper()),
        lower_(box_lower_.begin(), box_lower_.end()),
        upper_(box_upper_.begin(), box_upper_.end()),
        codings_(n_),
        bits_(n_),
        current_(size_, n_),
        next_(size_, n_),
        order_(size_),
        selection_(options.selection, size_, options.tournament_size),
        spare_(n_),
        best_x_(n_),
        principal_(options.frame == GaFrame::principal),
        unit_designs_(principal_ ? size_ * n_ : 0),
        unit_coordinates_(principal_ ? size_ * n_ : 0),
        spread_(options.restart_rule == GaRestartRule::spread),
        archive_(spread_ ? static_cast<std::size_t>(options.archive_size) : 0, n_),
        restart_policy_(options),
        gray_(options.coding == GaCoding::gray) {}

  [[noreturn]] void run() {
    derive_codings();
    fill_random(current_, 0);
    evaluate(current_, 0);
    for (;;) {  // ends when the evaluator's budget, target or time limit stops it
      if (stagnant_generations_ >= options_.stagnation_generations) {
        restart();
      } else {
        next_generation();
      }
    }
  }

 private:
  // The codings of the current intervals: the design variables' (box frame) or the frame's
  // coordinates' (rotated_).
  void derive_codings() {
    for (std::size_t j = 0; j < n_; ++j) {
      const int nb = options_.bits > 0
                         ? static_cast<int>(options_.bits)
                         : ga::bits_for_tolerance(upper_[j] - lower_[j],
                                                  options_.tolerance * (upper_[j] - lower_[j]));
      codings_[j] = ga::make_coding(lower_[j], upper_[j], nb);
      codings_[j].gray = gray_;
      bits_[j] = nb;
    }
  }

  std::uint64_t* codes(Population& p, std::size_t i) { return p.codes.data() + i * n_; }
  double* x(Population& p, std::size_t i) { return p.x.data() + i * n_; }

  void decode_row(Population& p, std::size_t i) {
    const std::uint64_t* c = codes(p, i);
    double* xi = x(p, i);
    for (std::size_t j = 0; j < n_; ++j)
      xi[j] = ga::decode(codings_[j], c[j]);
  }

  // Decodes rows first.. of p: in the box frame row by row; in a rotated frame the coordinates
  // of all rows first, then the designs in box units in one pass, clamped to the box.
  void decode_rows(Population& p, std::size_t first) {
    if (!rotated_) {
      for (std::size_t i = first; i < size_; ++i)
        decode_row(p, i);
      return;
    }
    // Both scratch arrays hold the batch coordinate by coordinate (see Frame::to_box_units).
    const std::size_t rows = size_ - first;
    for (std::size_t j = 0; j < n_; ++j)
      ga::decode_column(codings_[j], codes(p, first) + j, n_, rows,
                        unit_coordinates_.data() + j * rows);
    frame_.to_box_units(std::span(unit_coordinates_).first(rows * n_),
                        std::span(unit_designs_).first(rows * n_));
    for (std::size_t i = first; i < size_; ++i) {
      double* xi = x(p, i);
      for (std::size_t k = 0; k < n_; ++k) {
        const double z = unit_designs_[k * rows + (i - first)];
        xi[k] = z <= 0.0   ? box_lower_[k]
                : z >= 1.0 ? box_upper_[k]
                           : box_lower_[k] + z * (box_upper_[k] - box_lower_[k]);
      }
    }
  }

  double to_unit(double xk, std::size_t k) const {
    const double width = box_upper_[k] - box_lower_[k];
    return width > 0.0 ? (xk - box_lower_[k]) / width : 0.0;
  }

  // The "principal" coding (ga_frame.hpp): fits the frame to the current population, its best
  // `frame_share` giving the axes, and codes every design again in it, at the nearest
  // grid point of the new codings. The designs, their values and the elites stay as they are.
  void update_frame() {
    const auto best = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::llround(options_.frame_share * static_cast<double>(size_))),
        1, size_);
    rank_first(best);
    for (std::size_t r = 0; r < size_; ++r) {
      const double* xr = x(current_, order_[r]);
      for (std::size_t k = 0; k < n_; ++k)
        unit_designs_[r * n_ + k] = to_unit(xr[k], k);
    }
    frame_ = ga::principal_frame(unit_designs_, n_, best, options_.frame_margin, options_.min_width,
                                 unit_coordinates_);
    rotated_ = true;
    std::copy(frame_.lower.begin(), frame_.lower.end(), lower_.begin());
    std::copy(frame_.upper.begin(), frame_.upper.end(), upper_.begin());
    derive_codings();
    for (std::size_t r = 0; r < size_; ++r) {
      std::uint64_t* c = codes(current_, order_[r]);
      for (std::size_t j = 0; j < n_; ++j)
        c[j] = ga::encode(codings_[j], unit_coordinates_[r * n_ + j]);
    }
  }

  // Back to the box frame, with the current population's range of each variable as its
  // current interval (what the restart rules shrink or widen).
  void leave_frame() {
    if (!rotated_) return;
    rotated_ = false;
    for (std::size_t k = 0; k < n_; ++k)
      ga::variable_range(current_.x, n_, size_, k, lower_[k], upper_[k]);
  }

  // Random codes (uniform bits straight from the generator) for rows first.. of p.
  void fill_random(Population& p, std::size_t first) {
    for (std::size_t i = first; i < size_; ++i) {
      std::uint64_t* c = codes(p, i);
      for (std::size_t j = 0; j < n_; ++j)
        c[j] = rng_() & codings_[j].max_code();
      decode_row(p, i);
    }
  }

  // Evaluates rows first.. of p in one batch and updates the best design found.
  void evaluate(Population& p, std::size_t first) {
    const std::size_t count = size_ - first;
    if (count == 0) return;
    const auto values = std::span(p.values).subspan(first, count);
    evaluator_.evaluate_batch(std::span(p.x).subspan(first * n_, count * n_), values);
    for (std::size_t i = first; i < size_; ++i) {
      if (p.values[i] < best_value_) {
        best_value_ = p.values[i];
        std::copy_n(x(p, i), n_, best_x_.begin());
      }
    }
    if (evaluator_.shows_state()) show_population(p);
    // A generation counts as stagnant unless the best beats the value of the last counted
    // improvement by the relative tolerance, so that a creeping series of tiny gains does not
    // hold off a restart forever.
    if (improves_on(reference_value_)) {
      reference_value_ = best_value_;
      stagnant_generations_ = 0;
    } else {
      ++stagnant_generations_;
    }
  }

  // The population just evaluated, for a viewer (solver_state.hpp), with the current
  // intervals of the variables while the codes are in the box frame.
  void show_population(Population& p) {
    SolverState state;
    state.kind = "population";
    state.note = rotated_ ? "the generation; coded in the principal frame"
                          : "the generation; coded in the current intervals";
    for (std::size_t i = 0; i < size_; ++i)
      state.points.emplace_back(x(p, i), x(p, i) + n_);
    if (!rotated_) {
      state.lower.push_back(lower_);
      state.upper.push_back(upper_);
    }
    evaluator_.show_state(std::move(state));
  }

  // Row a of the current population ranks before row b: lower value, then lower index.
  bool better(std::size_t a, std::size_t b) const {
    return current_.values[a] < current_.values[b] ||
           (current_.values[a] == current_.values[b] && a < b);
  }

  bool improves_on(double reference) const {
    return ga::improves_on(best_value_, reference, options_.stagnation_tolerance);
  }

  // Fills order_ with the rows of the current population, the first `count` of them ranked
  // best first (all, for count = size_); the order of the rest does not matter.
  void rank_first(std::size_t count) {
    for (std::size_t i = 0; i < size_; ++i)
      order_[i] = i;
    const auto better = [this](std::size_t a, std::size_t b) { return this->better(a, b); };
    if (count >= size_) {
      std::sort(order_.begin(), order_.end(), better);
    } else {
      std::partial_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(count),
                        order_.end(), better);
    }
  }

  // Roulette reads every rank; otherwise at least the best design comes first: the archive
  // reads it even without elites.
  void sort_order() {
    rank_first(selection_.needs_ranking() ? size_ : std::max<std::size_t>(elites_, 1));
  }

  // Offers the current population's elites (at least its best design) to the archive.
  // Offering only these, once per generation, rather than every child keeps the archive's cost
  // a fraction of the generation's.
  // The first offered_rows_ rows are the last generation's elites, offered already; offering
  // them again could change nothing, since the archive's threshold only falls.
  void archive_elites() {
    for (std::size_t e = 0; e < std::max<std::size_t>(elites_, 1); ++e)
      if (order_[e] >= offered_rows_)
        archive_.offer(x(current_, order_[e]), current_.values[order_[e]]);
  }

  void next_generation() {
    if (principal_ && ++generations_in_frame_ >= options_.frame_interval) {
      update_frame();
      generations_in_frame_ = 0;
    }
    sort_order();
    if (spread_) archive_elites();
    for (std::size_t e = 0; e < elites_; ++e)
      copy_row(current_, order_[e], next_, e);
    // The crossover decision takes the high 32 bits of a draw (against the probability scaled
    // to 2^32), the cut the low 32 bits by multiply-shift.
    const auto crossover_threshold =
        static_cast<std::uint64_t>(std::ldexp(options_.crossover_probability, 32));
    Rng rng = rng_;  // a local copy: the stores into the children cannot alias it
    const int* bits = bits_.data();
    const double* values = current_.values.data();
    const std::size_t* order = order_.data();
    for (std::size_t i = elites_; i < size_; i += 2) {
      const std::uint64_t* a = codes(current_, selection_(rng, values, order));
      const std::uint64_t* b = codes(current_, selection_(rng, values, order));
      std::uint64_t* child_a = codes(next_, i);
      // With an odd number of children the last pair's second child is discarded.
      std::uint64_t* child_b = i + 1 < size_ ? codes(next_, i + 1) : spare_.data();
      for (std::size_t j = 0; j < n_; ++j) {
        const std::uint64_t r = rng();
        if ((r >> 32) < crossover_threshold) {
          const int nb = bits[j];
          const int cut =
              nb == 1 ? 0
                      : 1 + static_cast<int>(
                                ((r & 0xffffffffu) * static_cast<std::uint64_t>(nb - 1)) >> 32);
          ga::crossover(a[j], b[j], nb, cut, child_a[j], child_b[j]);
        } else {
          child_a[j] = a[j];
          child_b[j] = b[j];
        }
      }
    }
    rng_ = rng;
    const std::size_t children = size_ - elites_;
    mutation_.apply(std::span(next_.codes).subspan(elites_ * n_, children * n_), bits_, rng_);
    decode_rows(next_, elites_);
    std::swap(current_, next_);
    offered_rows_ = elites_;
    evaluate(current_, elites_);
  }

  void copy_row(Population& from, std::size_t i, Population& to, std::size_t k) {
    std::copy_n(codes(from, i), n_, codes(to, k));
    std::copy_n(x(from, i), n_, x(to, k));
    to.values[k] = from.values[i];
  }

  void restart() {
    if (spread_) {
      sort_order();
      archive_elites();
    }
    leave_frame();
    generations_in_frame_ = 0;
    // A zoom that found nothing better (by the stagnation tolerance) than the design it was
    // centred on sends the next population back to the whole box; after that the zooming
    // starts again.
    const bool zoom = restart_policy_.decide_zoom(best_value_, archive_.size());
    restart_policy_.set_intervals(zoom, archive_, best_x_, box_lower_, box_upper_, lower_, upper_);
    // A population from the whole box starts a new line of zooms: it is judged, and later
    // zoomed around, by its own best, not by the best found so far (the evaluator keeps that
    // one), or the old basin's value would declare it stagnant before it had a chance.
    if (!zoom) best_value_ = std::numeric_limits<double>::infinity();
    derive_codings();
    // The archive describes the current population's designs since this restart; the elite
    // below is its first entry.
    archive_.clear();
    if (spread_ && std::isfinite(best_value_) && zoom) archive_.offer(best_x_.data(), best_value_);
    offered_rows_ = 0;
    std::size_t first = 0;
    if (std::isfinite(best_value_) && zoom) {
      std::uint64_t* c = codes(current_, 0);
      for (std::size_t j = 0; j < n_; ++j)
        c[j] = ga::encode(codings_[j], best_x_[j]);
      // The elite keeps its exact design and value; its code is the nearest on the new grid.
      std::copy_n(best_x_.begin(), n_, x(current_, 0));
      current_.values[0] = best_value_;
      first = 1;
    }
    fill_random(current_, first);
    evaluate(current_, first);
    reference_value_ = best_value_;
    stagnant_generations_ = 0;
  }

  const GaOptions& options_;
  Evaluator& evaluator_;
  Rng rng_;
  ga::BitMutation mutation_;
  std::size_t n_;
  std::size_t size_;
  std::size_t elites_;
  std::span<const double> box_lower_, box_upper_;
  std::vector<double> lower_, upper_;  // the current search intervals (of the coordinates, when
                                       // rotated_)
  std::vector<ga::Coding> codings_;
  std::vector<int> bits_;
  Population current_, next_;
  std::vector<std::size_t> order_;
  ga::ParentSelection selection_;
  std::vector<std::uint64_t> spare_;
  std::vector<double> best_x_;
  bool principal_;
  bool rotated_ = false;  // the codes are coordinates in frame_, not the design variables
  ga::Frame frame_;
  long long generations_in_frame_ = 0;  // since the last frame update or restart
  // Scratch of update_frame() and decode_rows(): designs in box units and their coordinates.
  std::vector<double> unit_designs_;
  std::vector<double> unit_coordinates_;
  bool spread_;
  ga::Archive archive_;           // of the spread rule
  std::size_t offered_rows_ = 0;  // see archive_elites()
  ga::RestartPolicy restart_policy_;
  bool gray_;
  double best_value_ = std::numeric_limits<double>::infinity();
  double reference_value_ = std::numeric_limits<double>::infinity();  // see evaluate()
  long long stagnant_generations_ = 0;
};

}  // namespace

GeneticAlgorithm::GeneticAlgorithm(const Options& options)
    : Solver(std::string(kLabel.id), checked_options_map(options)), options_(options) {}

std::string GeneticAlgorithm::minimize(Evaluator& evaluator, std::uint64_t seed) const {
  Run(options_, evaluator, seed).run();
}

std::optional<std::string> GeneticAlgorithm::precheck(std::size_t dimension) const {
  // Run's members: two populations (codes, designs, values), the principal frame's copies of
  // the designs, the ranking arrays; the archive's designs and values.
  const double n = static_cast<double>(dimension);
  const double per_design =
      8.0 * (2 * (2 * n + 1) + (options_.frame == GaFrame::principal ? 2 * n : 0) + 2);
  const double population = static_cast<double>(options_.population);
  if (auto refused = memory_precheck(id(), "population", std::to_string(options_.population),
                                     population * per_design))
    return refused;
  const double archive = options_.restart_rule == GaRestartRule::spread
                             ? static_cast<double>(options_.archive_size)
                             : 0.0;
  return memory_precheck(id(), "archive_size", std::to_string(options_.archive_size),
                         archive * 8.0 * (n + 2));
}

}  // namespace gfo
