#include <gfo/report/compare.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <gfo/campaign/analysis.hpp>
#include <gfo/campaign/machine.hpp>
#include <gfo/campaign/statistics.hpp>
#include <gfo/common/json_number.hpp>
#include <gfo/common/text_table.hpp>
#include <gfo/report/conditions_verdict.hpp>
#include <gfo/report/value_format.hpp>

namespace gfo::report {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using PairKey = std::pair<std::string, std::string>;  // problem, label

// The analysis's groups by (problem, label): the order of the comparison.
std::map<PairKey, const campaign::GroupAnalysis*> by_key(const campaign::Analysis& analysis) {
  std::map<PairKey, const campaign::GroupAnalysis*> groups;
  for (const auto& group : analysis.groups)
    groups[{group.problem, group.solver_label}] = &group;
  return groups;
}

const campaign::SolverEntry* find_solver(const campaign::ResultSet& set, const std::string& label) {
  for (const auto& entry : set.campaign.solvers)
    if (entry.label == label) return &entry;
  return nullptr;
}

bool identical(const RunResult& a, const RunResult& b) {
  if (a.evaluations != b.evaluations || a.best_x != b.best_x || a.trace.size() != b.trace.size())
    return false;
  // Bitwise, with +infinity equal to itself: `best_f == best_f` says exactly that for doubles
  // that are not NaN, which results never hold.
  if (!(a.best_f == b.best_f)) return false;
  for (std::size_t i = 0; i < a.trace.size(); ++i)
    if (a.trace[i].evaluation != b.trace[i].evaluation || !(a.trace[i].best_f == b.trace[i].best_f))
      return false;
  return true;
}

double ratio_of(double numerator, double denominator) {
  if (std::isinf(numerator) && std::isinf(denominator)) return kNaN;
  if (denominator == 0.0) return numerator == 0.0 ? kNaN : kInfinity;
  return numerator / denominator;
}

// The two samples show no difference at all (see the contract): equal as sorted lists up to
// ties, or every value of both in one tie group (each ties with the smallest, as the rank test
// cuts its groups, mann_whitney.hpp).
bool no_difference(std::vector<double> a, std::vector<double> b, double tolerance) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  if (a.size() == b.size()) {
    bool equal = true;
    for (std::size_t i = 0; equal && i < a.size(); ++i)
      equal = tied(a[i], b[i], tolerance);
    if (equal) return true;
  }
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  const double smallest = std::min(a.front(), b.front());
  return tied(a.back(), smallest, tolerance) && tied(b.back(), smallest, tolerance) &&
         std::all_of(a.begin(), a.end(), [&](double v) { return tied(v, smallest, tolerance); }) &&
         std::all_of(b.begin(), b.end(), [&](double v) { return tied(v, smallest, tolerance); });
}

// The blocks a group's trials started in, each once.
std::vector<std::size_t> blocks_of(const campaign::GroupAnalysis& group) {
  std::set<std::size_t> blocks;
  for (const auto* trial : group.trials)
    if (trial->block) blocks.insert(*trial->block);
  return {blocks.begin(), blocks.end()};
}

MeasureComparison measure(std::string name, MeasureKind kind, const campaign::Sample& base_sample,
                          const campaign::Sample& new_sample, const CompareOptions& options,
                          const std::string& not_comparable) {
  MeasureComparison m;
  m.measure = std::move(name);
  m.kind = kind;
  m.base_values = base_sample.values;
  m.new_values = new_sample.values;
  m.base_median = base_sample.quartiles.median;
  m.new_median = new_sample.quartiles.median;
  m.ratio = ratio_of(m.new_median, m.base_median);
  m.comparable = kind == MeasureKind::quality || not_comparable.empty();
  if (!m.comparable) m.not_comparable = not_comparable;
  m.identical = no_difference(m.base_values, m.new_values, options.tie_tolerance);
  m.tested = m.comparable;
  m.minimum_p = minimum_p_value(m.new_values.size(), m.base_values.size());
  m.test = mann_whitney_u(m.new_values, m.base_values, MannWhitneyMethod::auto_select,
                          options.tie_tolerance);
  if (m.identical) {
    m.test.p_value = 1.0;
    m.test.probability_first_larger = 0.5;
  }
  if (m.test.probability_first_larger > 0.5) m.change = Change::worse;
  if (m.test.probability_first_larger < 0.5) m.change = Change::better;
  return m;
}

// A trial that failed or found no feasible point.
bool failed(const RunResult& run) {
  return run.termination == Termination::failed || !std::isfinite(run.best_f);
}

std::string json_text(const nlohmann::json* value) {
  if (value == nullptr) return "(missing)";
  return value->is_string() ? value->get<std::string>() : value->dump();
}

// The machine fields that make times comparable, by the contract; libraries one by one.
std::vector<std::string> machine_differences(const nlohmann::json& base,
                                             const nlohmann::json& next) {
  // The value under `key` of an object, or nullptr; names are looked up, never parsed.
  const auto member = [](const nlohmann::json* object,
                         const std::string& key) -> const nlohmann::json* {
    if (object == nullptr || !object->is_object()) return nullptr;
    const auto found = object->find(key);
    return found == object->end() ? nullptr : &*found;
  };
  std::vector<std::string> differences;
  const auto check = [&](const std::string& name, const nlohmann::json* a,
                         const nlohmann::json* b) {
    if ((a == nullptr && b == nullptr) || (a != nullptr && b != nullptr && *a == *b)) return;
    differences.push_back(name + ": BASE " + json_text(a) + ", NEW " + json_text(b));
  };
  for (const char* field : {"cpu_model", "cores", "os", "compiler", "compiler_flags", "build_type"})
    check(field, member(&base, field), member(&next, field));
  const nlohmann::json* base_libraries = member(&base, "libraries");
  const nlohmann::json* new_libraries = member(&next, "libraries");
  std::set<std::string> names;
  for (const auto* libraries : {base_libraries, new_libraries})
    if (libraries != nullptr && libraries->is_object())
      for (const auto& [name, version] : libraries->items())
        names.insert(name);
  if (names.empty()) check("libraries", base_libraries, new_libraries);
  for (const auto& name : names)
    check("libraries/" + name, member(base_libraries, name), member(new_libraries, name));
  return differences;
}

std::string options_text(const std::string& id, const ParameterMap& options) {
  std::string text = id;
  if (!options.empty()) {
    text += ' ';  // not " " + ..., which draws a false -Wrestrict from GCC 12
    text += format_parameter_list(options);
  }
  return text;
}

std::string verdict(const MeasureComparison& m) {
  if (m.identical) return "identical";
  if (!m.comparable) return "not comparable (" + m.not_comparable + ")";
  if (m.regression) return "REGRESSION";
  if (m.significant && m.change == Change::better) return "better";
  if (m.significant && m.change == Change::worse) return "worse, within ratio";
  if (m.underpowered) return "no significant change (cannot reach significance)";
  return "no significant change";
}

std::string change_name(Change change) {
  switch (change) {
    case Change::same:
      return "same";
    case Change::better:
      return "better";
    case Change::worse:
      return "worse";
  }
  return "same";
}

std::vector<std::vector<std::string>> measure_rows(const Comparison& c) {
  std::vector<std::vector<std::string>> rows = {{"problem", "solver", "identical", "measure",
                                                 "base median", "new median", "ratio", "calibrated",
                                                 "p", "p (Holm)", "verdict"}};
  for (const auto& pair : c.pairs) {
    bool first = true;
    for (const auto& m : pair.measures) {
      rows.push_back(
          {first ? pair.problem : "", first ? pair.solver_label : "",
           first ? std::to_string(pair.identical_trials) + "/" + std::to_string(pair.matched_trials)
                 : "",
           m.measure, format_value(m.base_median, 6), format_value(m.new_median, 6),
           format_value(m.ratio, 3),
           m.kind == MeasureKind::time ? format_value(m.normalised_ratio, 3) : "",
           format_value(m.test.p_value, 3), format_value(m.p_adjusted, 3), verdict(m)});
      first = false;
    }
    if (pair.base_failures > 0 || pair.new_failures > 0)
      rows.push_back({"", "", "", "failed or infeasible trials", std::to_string(pair.base_failures),
                      std::to_string(pair.new_failures), "", "", "", "",
                      pair.failure_regression ? "REGRESSION" : "no more than in BASE"});
  }
  return rows;
}

// What must be read first: the machines differ.
std::vector<std::string> machine_lines(const Comparison& c) {
  if (c.machine_differences.empty()) return {};
  std::vector<std::string> lines = {
      std::string("DIFFERENT MACHINES: BASE and NEW were not run on the same machine and build; ") +
      (c.times_compared ? "times are compared all the same (--compare-times-across-machines)"
                        : "times are shown but not comparable, and never a regression "
                          "(--compare-times-across-machines to test them)")};
  for (const auto& difference : c.machine_differences)
    lines.push_back("  " + difference);
  return lines;
}

// The two sets' conditions side by side.
std::vector<std::vector<std::string>> conditions_rows(const Comparison& c) {
  const auto& b = c.base_conditions;
  const auto& n = c.new_conditions;
  const auto ms = [](double seconds) { return format_value(seconds * 1000.0, 3) + " ms"; };
  const auto plain = [](double value) { return format_value(value, 3); };
  return {
      {"conditions", "BASE", "NEW"},
      {"blocks (s)", std::to_string(b.blocks) + " (" + format_value(b.duration_seconds, 3) + ")",
       std::to_string(n.blocks) + " (" + format_value(n.duration_seconds, 3) + ")"},
      {"calibration, objective", ms(b.calibration_seconds), ms(n.calibration_seconds)},
      {"calibration, arithmetic", ms(b.arithmetic_seconds), ms(n.arithmetic_seconds)},
      {"calibration spread", plain(b.calibration_spread), plain(n.calibration_spread)},
      {"load average", plain(b.load_average), plain(n.load_average)},
      {"other processes (cores)", plain(b.other_cpu), plain(n.other_cpu)},
      {"steal (cores)", plain(b.steal), plain(n.steal)},
      {"runnable threads", plain(b.runnable), plain(n.runnable)}};
}

// The verdict on conditions: a line, then the reasons.
std::vector<std::string> conditions_lines(const Comparison& c) {
  std::size_t pairs_apart = 0;
  for (const auto& pair : c.pairs)
    pairs_apart += pair.conditions_differences.empty() ? 0 : 1;
  std::vector<std::string> lines;
  if (!c.conditions_differences.empty()) {
    lines.push_back(
        std::string("DIFFERENT CONDITIONS: times were measured under other conditions; ") +
        (c.conditions_compared
             ? "they are compared all the same (--compare-times-across-conditions)"
             : "they are shown but not comparable, and never a regression "
               "(--compare-times-across-conditions to test them)"));
    for (const auto& reason : c.conditions_differences)
      lines.push_back("  " + reason);
  } else if (pairs_apart > 0) {
    lines.push_back("conditions: the same for the sets as a whole; " + std::to_string(pairs_apart) +
                    " of " + std::to_string(c.pairs.size()) +
                    " pairs ran under other conditions, their times " +
                    (c.options.compare_times_across_conditions
                         ? "compared all the same (--compare-times-across-conditions)"
                         : "not comparable (notes below)"));
  } else {
    lines.push_back("conditions: the same; times are compared");
  }
  return lines;
}

std::vector<std::string> pair_conditions_notes(const Comparison& c) {
  std::vector<std::string> notes;
  for (const auto& pair : c.pairs) {
    if (pair.conditions_differences.empty()) continue;
    std::string text =
        pair.problem + " / " + pair.solver_label + ": times under other conditions (";
    for (std::size_t i = 0; i < pair.conditions_differences.size(); ++i)
      text += (i == 0 ? "" : "; ") + pair.conditions_differences[i];
    notes.push_back(text + ")");
  }
  return notes;
}

std::string header_line(const Comparison& c) {
  std::ostringstream out;
  out << "BASE " << c.base_source << "\nNEW  " << c.new_source << "\nbudget " << c.budget
      << " evaluations; " << c.tests << " tests, Holm-corrected at alpha " << c.options.alpha
      << "; ties within a relative " << c.options.tie_tolerance
      << "; time regresses above a median ratio of " << c.options.time_ratio << "\n";
  return out.str();
}

// The smallest equal number of trials per set at which a test of a family of `tests` can be
// significant at `alpha`: min n with tests * 2 / C(2n, n) <= alpha.
std::size_t trials_needed(std::size_t tests, double alpha) {
  for (std::size_t n = 1; n < 1000; ++n)
    if (static_cast<double>(tests) * minimum_p_value(n, n) <= alpha) return n;
  return 1000;
}

std::vector<std::string> power_lines(const Comparison& c) {
  if (c.underpowered() == 0) return {};
  // The sample sizes of the underpowered measures, each once.
  std::set<std::pair<std::size_t, std::size_t>> sizes;
  for (const auto& pair : c.pairs)
    for (const auto& m : pair.measures)
      if (m.underpowered) sizes.insert({m.base_values.size(), m.new_values.size()});
  std::vector<std::string> lines;
  std::string text = std::to_string(c.underpowered()) + " of " + std::to_string(c.tests) +
                     " tests cannot reach significance at these repetition counts: ";
  bool first = true;
  for (const auto& [n, m] : sizes) {
    const double p_min = minimum_p_value(m, n);
    text += std::string(first ? "" : "; ") + std::to_string(n) + " BASE against " +
            std::to_string(m) + " NEW trials give p >= 2 / C(" + std::to_string(n + m) + ", " +
            std::to_string(std::min(n, m)) + ") = " + format_value(p_min, 3) + ", times " +
            std::to_string(c.tests) + " tests (Holm) " +
            format_value(p_min * static_cast<double>(c.tests), 3) + " > alpha " +
            format_value(c.options.alpha, 3);
    first = false;
  }
  lines.push_back(text);
  lines.push_back("at least " + std::to_string(trials_needed(c.tests, c.options.alpha)) +
                  " trials per set are needed for " + std::to_string(c.tests) + " tests at alpha " +
                  format_value(c.options.alpha, 3));
  return lines;
}

std::string verdict_line(const Comparison& c) {
  const std::size_t count = c.regressions();
  if (count > 0) return std::to_string(count) + (count == 1 ? " regression" : " regressions");
  if (!c.missing_pairs.empty()) {
    std::string list;
    for (std::size_t i = 0; i < c.missing_pairs.size() && i < 5; ++i)
      list += (i == 0 ? "" : ", ") + c.missing_pairs[i];
    if (c.missing_pairs.size() > 5) list += ", ...";
    return "inconclusive: no regression found, but NEW has no trials of " +
           std::to_string(c.missing_pairs.size()) + " (problem, solver) pair" +
           (c.missing_pairs.size() == 1 ? "" : "s") + " of BASE: " + list;
  }
  if (c.inconclusive()) return "inconclusive: no regression found, but too few trials to tell";
  return "no regression";
}

std::vector<std::string> option_notes(const Comparison& c) {
  std::vector<std::string> notes;
  for (const auto& pair : c.pairs)
    if (pair.options_differ)
      notes.push_back("solver '" + pair.solver_label + "' on " + pair.problem +
                      " has different settings: BASE " +
                      options_text(pair.base_solver_id, pair.base_options) + "; NEW " +
                      options_text(pair.new_solver_id, pair.new_options) +
                      " (compared all the same)");
  return notes;
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (std::size_t i = 0; i < seeds.size() && i < 5; ++i)
    text += (i == 0 ? "" : ", ") + std::to_string(seeds[i]);
  if (seeds.size() > 5) text += ", ...";
  return text;
}

std::vector<std::string> regression_list(const Comparison& c) {
  std::vector<std::string> list;
  for (const auto& pair : c.pairs) {
    if (pair.failure_regression)
      list.push_back(pair.problem + " / " + pair.solver_label + ": failed or infeasible trials " +
                     std::to_string(pair.base_failures) + " -> " +
                     std::to_string(pair.new_failures) +
                     (pair.newly_failed_seeds.empty()
                          ? std::string()
                          : "; succeeded in BASE, failed in NEW: " +
                                std::to_string(pair.newly_failed_seeds.size()) + " (seeds " +
                                seeds_text(pair.newly_failed_seeds) + ")"));
  }
  for (const auto& pair : c.pairs)
    for (const auto& m : pair.measures)
      if (m.regression)
        list.push_back(pair.problem + " / " + pair.solver_label + ": " + m.measure + " " +
                       format_value(m.base_median, 6) + " -> " + format_value(m.new_median, 6) +
                       " (p Holm " + format_value(m.p_adjusted, 3) + ")");
  return list;
}

}  // namespace

void CompareOptions::validate() const {
  if (!(tie_tolerance >= 0.0 && tie_tolerance < 1.0))
    throw std::invalid_argument("compare: tie_tolerance is " + format_value(tie_tolerance, 6) +
                                "; expected a relative tolerance in [0, 1), such as 1e-12");
  if (!(alpha > 0.0 && alpha < 1.0))
    throw std::invalid_argument("compare: alpha is " + format_value(alpha, 6) +
                                "; expected a level in (0, 1), such as 0.05");
  if (!(time_ratio >= 1.0) || !std::isfinite(time_ratio))
    throw std::invalid_argument("compare: time_ratio is " + format_value(time_ratio, 6) +
                                "; expected a finite ratio >= 1, such as 1.1");
}

bool PairComparison::regression() const {
  return failure_regression || std::any_of(measures.begin(), measures.end(),
                                           [](const MeasureComparison& m) { return m.regression; });
}

bool PairComparison::identical() const {
  return std::all_of(measures.begin(), measures.end(), [](const MeasureComparison& m) {
    return m.kind != MeasureKind::quality || m.identical;
  });
}

std::size_t Comparison::regressions() const {
  std::size_t count = 0;
  for (const auto& pair : pairs) {
    count += pair.failure_regression ? 1 : 0;
    for (const auto& m : pair.measures)
      count += m.regression ? 1 : 0;
  }
  return count;
}

std::size_t Comparison::underpowered() const {
  std::size_t count = 0;
  for (const auto& pair : pairs)
    for (const auto& m : pair.measures)
      count += m.underpowered ? 1 : 0;
  return count;
}

bool Comparison::inconclusive() const {
  return regressions() == 0 && (underpowered() > 0 || !missing_pairs.empty());
}

int exit_status(const Comparison& comparison) {
  if (comparison.regressions() > 0) return kCompareRegression;
  if (comparison.inconclusive()) return kCompareInconclusive;
  return kCompareNoRegression;
}

namespace {

// What holds for the sets as a whole: one budget, their machines and conditions.
void compare_sets(Comparison& c, const campaign::ResultSet& base, const campaign::ResultSet& next,
                  const CompareOptions& options) {
  if (base.campaign.budget != next.campaign.budget)
    throw CompareInputError("the budgets differ: " + c.base_source + " ran " +
                            std::to_string(base.campaign.budget) + " evaluations per trial, " +
                            c.new_source + " " + std::to_string(next.campaign.budget) +
                            "; evaluations and best values are only comparable at one budget");
  c.budget = base.campaign.budget;
  c.machine_differences = machine_differences(base.machine, next.machine);
  c.times_compared = c.machine_differences.empty() || options.compare_times_across_machines;
  c.base_conditions = campaign::summarize(base.conditions);
  c.new_conditions = campaign::summarize(next.conditions);
  c.conditions_differences = conditions_differences(
      c.base_conditions, c.new_conditions, options.time_ratio, ConditionsScope::whole_sets);
  c.conditions_compared =
      c.conditions_differences.empty() || options.compare_times_across_conditions;
  // Timings of one set that ran on several machines do not compare.
  if (const auto mixed = campaign::mixed_machines_warning(base))
    c.notes.push_back("BASE (" + c.base_source + "): " + *mixed);
  if (const auto mixed = campaign::mixed_machines_warning(next))
    c.notes.push_back("NEW (" + c.new_source + "): " + *mixed);
}

// The pair's trials matched by seed: failures, identical trials, seeds that newly fail.
void match_trials(PairComparison& pair, const Comparison& c, const campaign::GroupAnalysis& b,
                  const campaign::GroupAnalysis& n) {
  std::map<std::uint64_t, const campaign::Trial*> base_by_seed;
  for (const auto* trial : b.trials) {
    base_by_seed[trial->run.seed] = trial;
    pair.base_failures += failed(trial->run) ? 1 : 0;
  }
  for (const auto* trial : n.trials)
    pair.new_failures += failed(trial->run) ? 1 : 0;
  for (const auto* trial : n.trials) {
    const auto match = base_by_seed.find(trial->run.seed);
    if (match == base_by_seed.end()) continue;
    if (match->second->run.budget != trial->run.budget)
      throw CompareInputError("the budgets differ for " + pair.problem + " / " + pair.solver_label +
                              " seed " + std::to_string(trial->run.seed) + ": " +
                              std::to_string(match->second->run.budget) + " in " + c.base_source +
                              ", " + std::to_string(trial->run.budget) + " in " + c.new_source +
                              "; evaluations are only comparable at one budget");
    ++pair.matched_trials;
    if (identical(match->second->run, trial->run)) ++pair.identical_trials;
    if (!failed(match->second->run) && failed(trial->run))
      pair.newly_failed_seeds.push_back(trial->run.seed);
  }
  pair.failure_regression =
      !pair.newly_failed_seeds.empty() || pair.new_failures > pair.base_failures;
}

// The pair's measures, each compared unless its times are not comparable; a target of BASE
// that NEW lacks is noted in c.notes.
void add_measures(PairComparison& pair, Comparison& c, const campaign::GroupAnalysis& b,
                  const campaign::GroupAnalysis& n, const CompareOptions& options) {
  std::string times_not_comparable;
  if (!c.times_compared)
    times_not_comparable = "other machine";
  else if (!options.compare_times_across_conditions &&
           !(c.conditions_differences.empty() && pair.conditions_differences.empty()))
    times_not_comparable = "other conditions";
  const auto add = [&](std::string name, MeasureKind kind, const campaign::Sample& base_sample,
                       const campaign::Sample& new_sample) {
    pair.measures.push_back(
        measure(std::move(name), kind, base_sample, new_sample, options, times_not_comparable));
  };
  add("best_f", MeasureKind::quality, b.best_f, n.best_f);
  // Targets of this problem known to both sets, in BASE's order.
  for (const auto& base_target : b.targets) {
    const double target = base_target.target;
    const campaign::TargetAnalysis* new_target = n.find_target(target);
    if (!new_target) {
      c.notes.push_back(pair.problem + " / " + pair.solver_label + ": target " +
                        format_value(target, 10) + " only in BASE, not compared");
      continue;
    }
    add("evals_to_" + format_value(target, 10), MeasureKind::quality, base_target.evaluations,
        new_target->evaluations);
  }
  add("wall_seconds", MeasureKind::time, b.wall_seconds, n.wall_seconds);
  add("cpu_seconds", MeasureKind::time, b.cpu_seconds, n.cpu_seconds);
  add("objective_seconds", MeasureKind::time, b.objective_seconds, n.objective_seconds);
  add("solver_seconds", MeasureKind::time, b.solver_seconds, n.solver_seconds);
}

// Each time measure's ratio over the machine's speed while the pair ran, NEW over BASE: the
// median calibrations of the blocks its trials started in. The speed of this kind of machine
// changes within a run by a third and more (measured: a pair 1.45 times slower in one run of an
// idle machine than in another, its blocks' calibrations alike), so the pair's own blocks, not
// the sets'; the sets' where a pair has none.
void normalise_times(PairComparison& pair, const Comparison& c) {
  double speed = pair.new_conditions.calibration_seconds / pair.base_conditions.calibration_seconds;
  if (!(std::isfinite(speed) && speed > 0))
    speed = c.new_conditions.calibration_seconds / c.base_conditions.calibration_seconds;
  for (auto& m : pair.measures)
    if (m.kind == MeasureKind::time && std::isfinite(speed) && speed > 0)
      m.normalised_ratio = m.ratio / speed;
}

PairComparison compare_pair(Comparison& c, const PairKey& key, const campaign::GroupAnalysis& b,
                            const campaign::GroupAnalysis& n, const campaign::ResultSet& base,
                            const campaign::ResultSet& next, const CompareOptions& options) {
  PairComparison pair;
  pair.problem = key.first;
  pair.solver_label = key.second;
  pair.base_trials = b.trials.size();
  pair.new_trials = n.trials.size();
  pair.base_solver_id = b.solver_id;
  pair.new_solver_id = n.solver_id;
  if (const auto* entry = find_solver(base, key.second)) pair.base_options = entry->options;
  if (const auto* entry = find_solver(next, key.second)) pair.new_options = entry->options;
  pair.options_differ =
      pair.base_solver_id != pair.new_solver_id || pair.base_options != pair.new_options;
  match_trials(pair, c, b, n);
  // The pair's own conditions: those of the blocks its trials started in.
  pair.base_conditions = campaign::summarize(base.conditions, blocks_of(b));
  pair.new_conditions = campaign::summarize(next.conditions, blocks_of(n));
  if (c.conditions_differences.empty())
    pair.conditions_differences = conditions_differences(pair.base_conditions, pair.new_conditions,
                                                         options.time_ratio, ConditionsScope::pair);
  add_measures(pair, c, b, n, options);
  normalise_times(pair, c);
  return pair;
}

// Holm's family: the comparable measures, identical ones included (with p = 1: the family
// is fixed before the values are seen). A time across machines is not a hypothesis about
// the code, which the machine fields, not the values, decide.
void decide(Comparison& c, const CompareOptions& options) {
  std::vector<double> p_values;
  for (const auto& pair : c.pairs)
    for (const auto& m : pair.measures)
      if (m.tested) p_values.push_back(m.test.p_value);
  const std::vector<double> adjusted = holm_adjust(p_values);
  c.tests = p_values.size();
  std::size_t next_index = 0;
  for (auto& pair : c.pairs) {
    for (auto& m : pair.measures) {
      if (!m.tested) continue;
      m.p_adjusted = adjusted[next_index++];
      // An identical measure needs no power: no ranking could show less difference.
      m.underpowered = !m.identical && static_cast<double>(c.tests) * m.minimum_p > options.alpha;
      m.significant = m.p_adjusted <= options.alpha && m.change != Change::same;
      if (m.kind == MeasureKind::quality)
        m.regression = m.significant && m.change == Change::worse;
      else
        m.regression = m.significant && m.change == Change::worse && m.ratio > options.time_ratio &&
                       (std::isnan(m.normalised_ratio) || m.normalised_ratio > options.time_ratio);
    }
  }
}

}  // namespace

Comparison compare_results(const campaign::ResultSet& base, const campaign::ResultSet& next,
                           const CompareOptions& options, std::string base_source,
                           std::string new_source) {
  options.validate();
  Comparison c;
  c.base_source = std::move(base_source);
  c.new_source = std::move(new_source);
  c.options = options;
  compare_sets(c, base, next, options);

  const campaign::Analysis base_analysis = campaign::analyze(base);
  const campaign::Analysis new_analysis = campaign::analyze(next);
  const auto base_groups = by_key(base_analysis);
  const auto new_groups = by_key(new_analysis);
  for (const auto& [key, group] : base_groups)
    if (!new_groups.count(key)) c.missing_pairs.push_back(key.first + " / " + key.second);
  for (const auto& [key, group] : new_groups)
    if (!base_groups.count(key))
      c.notes.push_back(key.first + " / " + key.second + ": only in NEW, not compared");
  for (const auto& [key, base_group] : base_groups)
    if (const auto found = new_groups.find(key); found != new_groups.end())
      c.pairs.push_back(compare_pair(c, key, *base_group, *found->second, base, next, options));
  if (c.pairs.empty())
    throw CompareInputError(
        "the result sets have no (problem, solver) pair in common: " + c.base_source + " has " +
        std::to_string(base_groups.size()) + " pairs, " + c.new_source + " " +
        std::to_string(new_groups.size()) + "; compare runs of the same campaign");
  decide(c, options);
  return c;
}

std::string format_text(const Comparison& c) {
  std::string out;
  for (const auto& line : machine_lines(c))
    out += line + "\n";
  if (!out.empty()) out += "\n";
  out += align_columns(conditions_rows(c));
  for (const auto& line : conditions_lines(c))
    out += line + "\n";
  out += "\n" + header_line(c) + "\n" + align_columns(measure_rows(c));
  for (const auto& note : option_notes(c))
    out += "note: " + note + "\n";
  for (const auto& note : pair_conditions_notes(c))
    out += "note: " + note + "\n";
  for (const auto& note : c.notes)
    out += "note: " + note + "\n";
  for (const auto& line : power_lines(c))
    out += "note: " + line + "\n";
  const auto regressions = regression_list(c);
  out += "\n" + verdict_line(c) + (regressions.empty() ? "\n" : ":\n");
  for (const auto& line : regressions)
    out += "  " + line + "\n";
  return out;
}

std::string format_markdown(const Comparison& c) {
  std::string out = "# gfobench compare\n\n";
  const auto machines = machine_lines(c);
  for (std::size_t i = 0; i < machines.size(); ++i)
    out += i == 0 ? "**" + machines[i] + "**\n\n" : "- " + machines[i].substr(2) + "\n";
  if (!machines.empty()) out += "\n";
  out += "- BASE: `" + c.base_source + "`\n- NEW: `" + c.new_source + "`\n";
  out += "- budget " + std::to_string(c.budget) + " evaluations; " + std::to_string(c.tests) +
         " Mann-Whitney U tests, Holm-corrected at alpha " + format_value(c.options.alpha, 6) +
         "; ties within a relative " + format_value(c.options.tie_tolerance, 6) +
         "; time regresses above a median ratio of " + format_value(c.options.time_ratio, 6) +
         "\n\n";
  const auto regressions = regression_list(c);
  std::string verdict_text = verdict_line(c);
  verdict_text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(verdict_text[0])));
  out += "**" + verdict_text + (regressions.empty() ? ".**\n\n" : ":**\n\n");
  for (const auto& line : power_lines(c))
    out += "- " + line + "\n";
  if (c.underpowered() > 0) out += "\n";
  for (const auto& line : regressions)
    out += "- " + line + "\n";
  if (!regressions.empty()) out += "\n";
  out += markdown_table(conditions_rows(c), 1, 2);
  out += "\n";
  const auto conditions = conditions_lines(c);
  for (std::size_t i = 0; i < conditions.size(); ++i)
    out += i == 0 ? "**" + conditions[i] + "**\n\n" : "- " + conditions[i].substr(2) + "\n";
  if (conditions.size() > 1) out += "\n";
  out += markdown_table(measure_rows(c), 4, 9);
  auto notes = option_notes(c);
  for (const auto& note : pair_conditions_notes(c))
    notes.push_back(note);
  if (!notes.empty() || !c.notes.empty()) out += "\nNotes:\n\n";
  for (const auto& note : notes)
    out += "- " + note + "\n";
  for (const auto& note : c.notes)
    out += "- " + note + "\n";
  return out;
}

nlohmann::json to_json(const Comparison& c) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& pair : c.pairs) {
    nlohmann::json measures = nlohmann::json::array();
    for (const auto& m : pair.measures) {
      measures.push_back({
          {"measure", m.measure},
          {"kind", m.kind == MeasureKind::quality ? "quality" : "time"},
          {"base_median", number_or_null(m.base_median)},
          {"new_median", number_or_null(m.new_median)},
          {"ratio", number_or_null(m.ratio)},
          {"normalised_ratio", number_or_null(m.normalised_ratio)},
          {"u_new", m.test.u_first},
          {"method", std::string(to_string(m.test.method))},
          {"ties", m.test.ties},
          {"p", m.test.p_value},
          {"p_holm", m.p_adjusted},
          {"change", change_name(m.change)},
          {"identical", m.identical},
          {"comparable", m.comparable},
          {"not_comparable", m.not_comparable},
          {"tested", m.tested},
          {"minimum_p", m.minimum_p},
          {"underpowered", m.underpowered},
          {"verdict", verdict(m)},
          {"significant", m.significant},
          {"regression", m.regression},
      });
    }
    pairs.push_back({
        {"problem", pair.problem},
        {"solver", pair.solver_label},
        {"base_solver_id", pair.base_solver_id},
        {"new_solver_id", pair.new_solver_id},
        {"base_options", pair.base_options},
        {"new_options", pair.new_options},
        {"options_differ", pair.options_differ},
        {"base_trials", pair.base_trials},
        {"new_trials", pair.new_trials},
        {"matched_trials", pair.matched_trials},
        {"identical_trials", pair.identical_trials},
        {"identical", pair.identical()},
        {"base_failures", pair.base_failures},
        {"new_failures", pair.new_failures},
        {"newly_failed_seeds", pair.newly_failed_seeds},
        {"failure_regression", pair.failure_regression},
        {"regression", pair.regression()},
        {"conditions_differences", pair.conditions_differences},
        {"measures", measures},
    });
  }
  const int status = exit_status(c);
  return {{"machines_differ", !c.machine_differences.empty()},
          {"machine_differences", c.machine_differences},
          {"times_compared", c.times_compared},
          {"conditions",
           {{"base", campaign::to_json(c.base_conditions)},
            {"new", campaign::to_json(c.new_conditions)},
            {"differences", c.conditions_differences},
            {"compared", c.conditions_compared}}},
          {"base", c.base_source},
          {"new", c.new_source},
          {"budget", c.budget},
          {"alpha", c.options.alpha},
          {"time_ratio", c.options.time_ratio},
          {"tie_tolerance", c.options.tie_tolerance},
          {"tests", c.tests},
          {"regressions", c.regressions()},
          {"underpowered_tests", c.underpowered()},
          {"inconclusive", c.inconclusive()},
          {"missing_pairs", c.missing_pairs},
          {"status", status == kCompareRegression     ? "regression"
                     : status == kCompareInconclusive ? "inconclusive"
                                                      : "no regression"},
          {"exit_status", status},
          {"pairs", pairs},
          {"notes", c.notes}};
}

}  // namespace gfo::report
