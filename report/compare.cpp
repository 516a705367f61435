#include <gfo/common/text_table.hpp>
#include <gfo/report/compare.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <gfo/campaign/analysis.hpp>
#include <gfo/campaign/machine.hpp>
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
    groups[{group.problem, group.solver}] = &group;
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

MeasureComparison measure(std::string name, MeasureKind kind, const campaign::Sample& base_sample,
                          const campaign::Sample& new_sample) {
  MeasureComparison m;
  m.measure = std::move(name);
  m.kind = kind;
  m.base_values = base_sample.values;
  m.new_values = new_sample.values;
  m.base_median = base_sample.quartiles.median;
  m.new_median = new_sample.quartiles.median;
  m.ratio = ratio_of(m.new_median, m.base_median);
  m.test = mann_whitney_u(m.new_values, m.base_values);
  if (m.test.probability_first_larger > 0.5) m.change = Change::worse;
  if (m.test.probability_first_larger < 0.5) m.change = Change::better;
  return m;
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
  if (m.regression) return "REGRESSION";
  if (m.significant && m.change == Change::better) return "better";
  if (m.significant && m.change == Change::worse) return "worse, within ratio";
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

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::vector<std::vector<std::string>> measure_rows(const Comparison& c) {
  std::vector<std::vector<std::string>> rows = {{"problem", "solver", "identical", "measure",
                                                 "base median", "new median", "ratio", "p",
                                                 "p (Holm)", "verdict"}};
  for (const auto& pair : c.pairs) {
    bool first = true;
    for (const auto& m : pair.measures) {
      rows.push_back(
          {first ? pair.problem : "", first ? pair.solver : "",
           first ? std::to_string(pair.identical_trials) + "/" + std::to_string(pair.matched_trials)
                 : "",
           m.measure, format_value(m.base_median, 6), format_value(m.new_median, 6),
           format_value(m.ratio, 3), format_value(m.test.p_value, 3), format_value(m.p_adjusted, 3),
           verdict(m)});
      first = false;
    }
  }
  return rows;
}

std::string header_line(const Comparison& c) {
  std::ostringstream out;
  out << "BASE " << c.base_source << "\nNEW  " << c.new_source << "\nbudget " << c.budget
      << " evaluations; " << c.tests << " tests, Holm-corrected at alpha " << c.options.alpha
      << "; time regresses above a median ratio of " << c.options.time_ratio << "\n";
  return out.str();
}

std::vector<std::string> option_notes(const Comparison& c) {
  std::vector<std::string> notes;
  for (const auto& pair : c.pairs)
    if (pair.options_differ)
      notes.push_back(
          "solver '" + pair.solver + "' on " + pair.problem + " has different settings: BASE " +
          options_text(pair.base_solver_id, pair.base_options) + "; NEW " +
          options_text(pair.new_solver_id, pair.new_options) + " (compared all the same)");
  return notes;
}

std::vector<std::string> regression_list(const Comparison& c) {
  std::vector<std::string> list;
  for (const auto& pair : c.pairs)
    for (const auto& m : pair.measures)
      if (m.regression)
        list.push_back(pair.problem + " / " + pair.solver + ": " + m.measure + " " +
                       format_value(m.base_median, 6) + " -> " + format_value(m.new_median, 6) +
                       " (p Holm " + format_value(m.p_adjusted, 3) + ")");
  return list;
}

}  // namespace

void CompareOptions::validate() const {
  if (!(alpha > 0.0 && alpha < 1.0))
    throw std::invalid_argument("compare: alpha is " + format_value(alpha, 6) +
                                "; expected a level in (0, 1), such as 0.05");
  if (!(time_ratio >= 1.0) || !std::isfinite(time_ratio))
    throw std::invalid_argument("compare: time_ratio is " + format_value(time_ratio, 6) +
                                "; expected a finite ratio >= 1, such as 1.1");
}

bool PairComparison::regression() const {
  return std::any_of(measures.begin(), measures.end(),
                     [](const MeasureComparison& m) { return m.regression; });
}

std::size_t Comparison::regressions() const {
  std::size_t count = 0;
  for (const auto& pair : pairs)
    for (const auto& m : pair.measures)
      count += m.regression ? 1 : 0;
  return count;
}

Comparison compare_results(const campaign::ResultSet& base, const campaign::ResultSet& next,
                           const CompareOptions& options, std::string base_source,
                           std::string new_source) {
  options.validate();
  Comparison c;
  c.base_source = std::move(base_source);
  c.new_source = std::move(new_source);
  c.options = options;
  if (base.campaign.budget != next.campaign.budget)
    throw CompareInputError("the budgets differ: " + c.base_source + " ran " +
                            std::to_string(base.campaign.budget) + " evaluations per trial, " +
                            c.new_source + " " + std::to_string(next.campaign.budget) +
                            "; evaluations and best values are only comparable at one budget");
  c.budget = base.campaign.budget;
  // Timings of one set that ran on several machines do not compare.
  if (const auto mixed = campaign::mixed_machines_warning(base))
    c.notes.push_back("BASE (" + c.base_source + "): " + *mixed);
  if (const auto mixed = campaign::mixed_machines_warning(next))
    c.notes.push_back("NEW (" + c.new_source + "): " + *mixed);

  const campaign::Analysis base_analysis = campaign::analyze(base);
  const campaign::Analysis new_analysis = campaign::analyze(next);
  const auto base_groups = by_key(base_analysis);
  const auto new_groups = by_key(new_analysis);
  for (const auto& [key, group] : base_groups)
    if (!new_groups.count(key))
      c.notes.push_back(key.first + " / " + key.second + ": only in BASE, not compared");
  for (const auto& [key, group] : new_groups)
    if (!base_groups.count(key))
      c.notes.push_back(key.first + " / " + key.second + ": only in NEW, not compared");

  for (const auto& [key, base_group] : base_groups) {
    const auto found = new_groups.find(key);
    if (found == new_groups.end()) continue;
    const campaign::GroupAnalysis& b = *base_group;
    const campaign::GroupAnalysis& n = *found->second;
    PairComparison pair;
    pair.problem = key.first;
    pair.solver = key.second;
    pair.base_trials = b.trials.size();
    pair.new_trials = n.trials.size();
    pair.base_solver_id = b.solver_id;
    pair.new_solver_id = n.solver_id;
    if (const auto* entry = find_solver(base, key.second)) pair.base_options = entry->options;
    if (const auto* entry = find_solver(next, key.second)) pair.new_options = entry->options;
    pair.options_differ =
        pair.base_solver_id != pair.new_solver_id || pair.base_options != pair.new_options;

    std::map<std::uint64_t, const campaign::Trial*> base_by_seed;
    for (const auto* trial : b.trials)
      base_by_seed[trial->run.seed] = trial;
    for (const auto* trial : n.trials) {
      const auto match = base_by_seed.find(trial->run.seed);
      if (match == base_by_seed.end()) continue;
      if (match->second->run.budget != trial->run.budget)
        throw CompareInputError("the budgets differ for " + key.first + " / " + key.second +
                                " seed " + std::to_string(trial->run.seed) + ": " +
                                std::to_string(match->second->run.budget) + " in " + c.base_source +
                                ", " + std::to_string(trial->run.budget) + " in " + c.new_source +
                                "; evaluations are only comparable at one budget");
      ++pair.matched_trials;
      if (identical(match->second->run, trial->run)) ++pair.identical_trials;
    }

    pair.measures.push_back(measure("best_f", MeasureKind::quality, b.best_f, n.best_f));
    // Targets of this problem known to both sets, in BASE's order.
    for (const auto& base_target : b.targets) {
      const double target = base_target.target;
      const campaign::TargetAnalysis* new_target = n.find_target(target);
      if (!new_target) {
        c.notes.push_back(key.first + " / " + key.second + ": target " + format_value(target, 10) +
                          " only in BASE, not compared");
        continue;
      }
      pair.measures.push_back(measure("evals_to_" + format_value(target, 10), MeasureKind::quality,
                                      base_target.evaluations, new_target->evaluations));
    }
    pair.measures.push_back(
        measure("wall_seconds", MeasureKind::time, b.wall_seconds, n.wall_seconds));
    pair.measures.push_back(
        measure("objective_seconds", MeasureKind::time, b.objective_seconds, n.objective_seconds));
    pair.measures.push_back(
        measure("solver_seconds", MeasureKind::time, b.solver_seconds, n.solver_seconds));
    c.pairs.push_back(std::move(pair));
  }
  if (c.pairs.empty())
    throw CompareInputError(
        "the result sets have no (problem, solver) pair in common: " + c.base_source + " has " +
        std::to_string(base_groups.size()) + " pairs, " + c.new_source + " " +
        std::to_string(new_groups.size()) + "; compare runs of the same campaign");

  std::vector<double> p_values;
  for (const auto& pair : c.pairs)
    for (const auto& m : pair.measures)
      p_values.push_back(m.test.p_value);
  const std::vector<double> adjusted = holm_adjust(p_values);
  c.tests = p_values.size();
  std::size_t next_index = 0;
  for (auto& pair : c.pairs) {
    for (auto& m : pair.measures) {
      m.p_adjusted = adjusted[next_index++];
      m.significant = m.p_adjusted <= options.alpha && m.change != Change::same;
      if (m.kind == MeasureKind::quality)
        m.regression = m.significant && m.change == Change::worse;
      else
        m.regression = m.significant && m.change == Change::worse && m.ratio > options.time_ratio;
    }
  }
  return c;
}

std::string format_text(const Comparison& c) {
  std::string out = header_line(c) + "\n" + align_columns(measure_rows(c));
  for (const auto& note : option_notes(c))
    out += "note: " + note + "\n";
  for (const auto& note : c.notes)
    out += "note: " + note + "\n";
  const auto regressions = regression_list(c);
  if (regressions.empty()) {
    out += "\nno regression\n";
  } else {
    out += '\n';
    out += std::to_string(regressions.size());
    out += regressions.size() == 1 ? " regression:\n" : " regressions:\n";
    for (const auto& line : regressions)
      out += "  " + line + "\n";
  }
  return out;
}

std::string format_markdown(const Comparison& c) {
  std::string out = "# gfobench compare\n\n";
  out += "- BASE: `" + c.base_source + "`\n- NEW: `" + c.new_source + "`\n";
  out += "- budget " + std::to_string(c.budget) + " evaluations; " + std::to_string(c.tests) +
         " Mann-Whitney U tests, Holm-corrected at alpha " + format_value(c.options.alpha, 6) +
         "; time regresses above a median ratio of " + format_value(c.options.time_ratio, 6) +
         "\n\n";
  const auto regressions = regression_list(c);
  out += regressions.empty() ? "**No regression.**\n\n"
                             : "**" + std::to_string(regressions.size()) + " regression" +
                                   (regressions.size() == 1 ? "" : "s") + ":**\n\n";
  for (const auto& line : regressions)
    out += "- " + line + "\n";
  if (!regressions.empty()) out += "\n";
  const auto rows = measure_rows(c);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out += "|";
    for (const auto& cell : rows[r])
      out += " " + cell + " |";
    out += "\n";
    if (r == 0) {
      out += "|";
      for (std::size_t i = 0; i < rows[r].size(); ++i)
        out += i >= 4 && i <= 8 ? " ---: |" : " --- |";
      out += "\n";
    }
  }
  const auto notes = option_notes(c);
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
          {"u_new", m.test.u_first},
          {"method", std::string(to_string(m.test.method))},
          {"ties", m.test.ties},
          {"p", m.test.p_value},
          {"p_holm", m.p_adjusted},
          {"change", change_name(m.change)},
          {"significant", m.significant},
          {"regression", m.regression},
      });
    }
    pairs.push_back({
        {"problem", pair.problem},
        {"solver", pair.solver},
        {"base_solver_id", pair.base_solver_id},
        {"new_solver_id", pair.new_solver_id},
        {"base_options", pair.base_options},
        {"new_options", pair.new_options},
        {"options_differ", pair.options_differ},
        {"base_trials", pair.base_trials},
        {"new_trials", pair.new_trials},
        {"matched_trials", pair.matched_trials},
        {"identical_trials", pair.identical_trials},
        {"regression", pair.regression()},
        {"measures", measures},
    });
  }
  return {{"base", c.base_source},
          {"new", c.new_source},
          {"budget", c.budget},
          {"alpha", c.options.alpha},
          {"time_ratio", c.options.time_ratio},
          {"tests", c.tests},
          {"regressions", c.regressions()},
          {"pairs", pairs},
          {"notes", c.notes}};
}

}  // namespace gfo::report
