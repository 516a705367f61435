// The ga's options: names, rules and meanings (options.hpp).
#include <gfo/solvers/ga.hpp>

#include "solvers/ga/coding.hpp"

namespace gfo {

const OptionTable<GaOptions>& GaOptions::table() {
  static const OptionTable<GaOptions> table = [] {
    OptionTable<GaOptions> t{std::string(GeneticAlgorithm::kLabel.id)};
    t.option(&GaOptions::population, "population", "designs per generation").at_least(2);
    t.option(&GaOptions::crossover_probability, "crossover_probability",
             "probability that a variable's bit strings are crossed over")
        .range(0.0, 1.0);
    t.option(&GaOptions::mutation_probability, "mutation_probability",
             "probability that a bit flips")
        .range(0.0, 1.0);
    t.option(&GaOptions::bits, "bits", "bits per variable; 0: derived from tolerance (eq. 19)")
        .range(0, ga::kMaxBits);
    t.option(&GaOptions::coding, "coding", kGaCodings,
             "code of a variable's grid index: reflected Gray code or plain binary");
    t.option(&GaOptions::tolerance, "tolerance",
             "coding tolerance relative to each interval, used when bits = 0: nb = "
             "ceil(log2(1 / tolerance)) (eq. 19)")
        .above(0.0)
        .below(1.0);
    t.option(&GaOptions::selection, "selection", kGaSelections,
             "parent choice; roulette uses linear rank weights");
    t.option(&GaOptions::tournament_size, "tournament_size", "designs compared per tournament")
        .at_least(1);
    t.check("tournament_size", "at most population",
            [](const GaOptions& o) { return o.tournament_size <= o.population; });
    t.option(&GaOptions::elites, "elites", "best designs passed unchanged to the next generation")
        .at_least(0);
    t.check("elites", "below population",
            [](const GaOptions& o) { return o.elites < o.population; });
    t.option(&GaOptions::stagnation_generations, "stagnation_generations",
             "generations without improvement of the best before a restart")
        .at_least(1);
    t.option(&GaOptions::stagnation_tolerance, "stagnation_tolerance",
             "relative decrease of the best value that counts as an improvement")
        .at_least(0.0)
        .below(1.0);
    t.option(&GaOptions::frame, "frame", kGaFrames,
             "what the bit strings code: coordinates along the principal axes of the better "
             "designs, refitted every frame_interval generations, or the design variables "
             "themselves (the paper's coding)");
    t.option(&GaOptions::frame_interval, "frame_interval",
             "principal frame: generations between two fits")
        .at_least(1);
    t.option(&GaOptions::frame_share, "frame_share",
             "principal frame: share of the population, best first, whose covariance gives the "
             "axes")
        .above(0.0)
        .at_most(1.0);
    t.option(&GaOptions::frame_margin, "frame_margin",
             "principal frame: widening of the population's range along each axis, on each "
             "side, relative to the range")
        .at_least(0.0);
    t.option(&GaOptions::restart_rule, "restart_rule", kGaRestartRules,
             "intervals at a restart: the range of the archived best designs widened by the "
             "margin, or the current intervals shrunk around the best design");
    t.option(&GaOptions::archive_size, "archive_size",
             "best distinct designs kept for the spread restart rule")
        .at_least(1);
    t.option(&GaOptions::restart_margin, "restart_margin",
             "spread rule: widening of the archive's range on each side, relative to the range")
        .at_least(0.0);
    t.option(&GaOptions::restart_shrink, "restart_shrink",
             "centred rule: interval width factor at a restart; spread rule: least width factor; "
             "clipped to the box")
        .above(0.0)
        .at_most(1.0);
    t.option(&GaOptions::min_width, "min_width",
             "floor of an interval's width at restarts, relative to the original width")
        .range(0.0, 1.0);
    return t;
  }();
  return table;
}

}  // namespace gfo
