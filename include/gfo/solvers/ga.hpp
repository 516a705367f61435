// The binary-coded genetic algorithm of the paper's program GOOD (Segla, Kalker-Kalkman, Schwab
// 1998, Sections 3.1-3.2), with the user's interactive restarts replaced by a fixed rule.
//
// Each variable's search interval is coded in nb bits (equation 19: nb from `tolerance`, or
// `bits`), as a grid index in Gray code or plain binary. A generation keeps the best `elites`
// and breeds the rest by selection, single-point crossover per variable and bit-flip mutation,
// evaluated in one batch. When the best stops improving, a restart draws a new population in
// intervals around where the better designs were found (`restart_rule`), or, when a zoom
// found nothing better, in the whole box. In the default principal frame the bit strings code
// coordinates along the principal axes of the better designs rather than the variables.
// The method, its rules and the measurements behind the defaults: docs/solvers/ga.md.
//
// The solver never stops by itself: the evaluator's budget, target or time limit ends the run.
// All randomness comes from one gfo::Rng seeded by minimize().
#pragma once

#include <cstdint>
#include <string>

#include <gfo/solvers/solver.hpp>

namespace gfo {

// The ga's rules, each with the one table of its names (as in campaign files and --set).
enum class GaCoding { gray, binary };             // binary: the paper's, with Hamming cliffs
enum class GaSelection { tournament, roulette };  // roulette: linear rank weights
enum class GaFrame { principal, box };            // box: the design variables, the paper's coding
enum class GaRestartRule { spread, centred };     // the archive's range, or around the best

inline constexpr EnumName<GaCoding> kGaCodings[] = {{GaCoding::gray, "gray"},
                                                    {GaCoding::binary, "binary"}};
inline constexpr EnumName<GaSelection> kGaSelections[] = {{GaSelection::tournament, "tournament"},
                                                          {GaSelection::roulette, "roulette"}};
inline constexpr EnumName<GaFrame> kGaFrames[] = {{GaFrame::principal, "principal"},
                                                  {GaFrame::box, "box"}};
inline constexpr EnumName<GaRestartRule> kGaRestartRules[] = {{GaRestartRule::spread, "spread"},
                                                              {GaRestartRule::centred, "centred"}};

// The defaults are the measured ones of docs/solvers/ga.md; ranges and meanings are in table().
struct GaOptions {
  long long population = 100;          // designs per generation ("f.i. 100 robots")
  double crossover_probability = 0.9;  // per variable
  double mutation_probability = 0.01;  // per bit
  long long bits = 0;                  // bits per variable; 0: from `tolerance` (eq. 19)
  GaCoding coding = GaCoding::gray;
  double tolerance = 1e-4;  // relative to each current interval, when bits = 0
  GaSelection selection = GaSelection::tournament;
  long long tournament_size = 2;  // designs compared per tournament
  long long elites = 10;          // best designs passed unchanged to the next generation
  GaFrame frame = GaFrame::principal;
  long long frame_interval = 10;          // generations between two fits of the principal frame
  double frame_share = 0.5;               // best share of the population that sets its axes
  double frame_margin = 0.6;              // widening of the population's range along each axis
  long long stagnation_generations = 20;  // generations without improvement before a restart
  double stagnation_tolerance = 1e-2;     // relative improvement of the best that counts as one
  GaRestartRule restart_rule = GaRestartRule::spread;
  long long archive_size = 100;  // best distinct designs kept for the spread rule
  double restart_margin = 0.5;   // spread: widening on each side, relative to the range
  double restart_shrink = 0.5;   // centred: width factor; spread: least factor
  double min_width = 1e-9;       // floor of an interval's width, relative to the box's

  // Names, rules and meanings of the fields (options.hpp; defined in solvers/ga/options.cpp).
  static const OptionTable<GaOptions>& table();
  bool operator==(const GaOptions&) const = default;
};

class GeneticAlgorithm final : public Solver {
 public:
  static constexpr SolverLabel kLabel = {
      "ga", "genetic", "GOOD's binary-coded genetic algorithm with restarts in shrunk intervals"};
  using Options = GaOptions;
  explicit GeneticAlgorithm(const Options& options = {});
  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override;
  // The memory of the populations (population x dimension) and of the archive.
  std::optional<std::string> precheck(std::size_t dimension) const override;

 private:
  Options options_;
};

}  // namespace gfo
