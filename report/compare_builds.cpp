#include <gfo/report/compare_builds.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include <gfo/common/text_table.hpp>
#include <gfo/report/mann_whitney.hpp>
#include <gfo/report/value_format.hpp>

namespace gfo::report {

namespace {

constexpr const char* kMeasures[] = {"wall_seconds", "cpu_seconds", "objective_seconds",
                                     "solver_seconds"};

double time_of(const RunResult& run, const std::string& measure) {
  if (measure == "wall_seconds") return run.wall_seconds;
  if (measure == "cpu_seconds") return run.cpu_seconds;
  if (measure == "objective_seconds") return run.objective_seconds;
  return std::max(0.0, run.wall_seconds - run.objective_seconds);
}

// log(NEW / OLD) of `measure` over the trials at `indices`, leaving out zero times.
std::vector<double> log_ratios(const campaign::ResultSet& old_results,
                               const campaign::ResultSet& new_results,
                               const std::vector<std::size_t>& indices,
                               const std::string& measure) {
  std::vector<double> logs;
  for (const std::size_t i : indices) {
    const double a = time_of(old_results.trials[i].run, measure);
    const double b = time_of(new_results.trials[i].run, measure);
    if (a > 0 && b > 0 && std::isfinite(a) && std::isfinite(b)) logs.push_back(std::log(b / a));
  }
  return logs;
}

PairedMeasure paired_measure(const std::string& name, const std::vector<double>& logs,
                             const BuildsOptions& options) {
  PairedMeasure m;
  m.measure = name;
  m.test = signed_rank(logs, 1.0 - options.confidence, options.tie_tolerance);
  m.ratio = std::exp(m.test.estimate);
  m.lower = std::exp(m.test.lower);
  m.upper = std::exp(m.test.upper);
  return m;
}

// Holm over `measures`, then the verdicts.
void decide(std::vector<PairedMeasure*> measures, const BuildsOptions& options) {
  std::vector<double> p;
  for (const auto* m : measures)
    p.push_back(m->test.p_value);
  const auto adjusted = holm_adjust(p);
  for (std::size_t i = 0; i < measures.size(); ++i) {
    PairedMeasure& m = *measures[i];
    m.p_adjusted = adjusted[i];
    m.significant = m.p_adjusted <= options.alpha;
    m.regression = m.significant && m.ratio > options.time_ratio;
  }
}

std::string verdict(const PairedMeasure& m, const BuildsOptions& options) {
  if (m.test.nonzero == 0) return "no difference";
  if (m.regression) return "REGRESSION";
  if (m.significant && m.ratio < 1.0 / options.time_ratio) return "faster";
  if (m.significant) return "changed, within ratio";
  if (m.underpowered) return "no significant change (cannot reach significance)";
  return "no significant change";
}

std::string interval_text(const PairedMeasure& m) {
  return "[" + format_value(m.lower, 4) + ", " + format_value(m.upper, 4) + "]";
}

std::vector<std::string> row(const std::string& problem, const std::string& solver,
                             const PairedMeasure& m, const BuildsOptions& options) {
  return {problem,
          solver,
          m.measure,
          std::to_string(m.test.n),
          format_value(m.ratio, 4),
          interval_text(m),
          format_value(m.test.p_value, 3),
          format_value(m.p_adjusted, 3),
          verdict(m, options)};
}

const std::vector<std::string> kHeader = {"problem",  "solver", "measure",  "trials", "ratio",
                                          "interval", "p",      "p (Holm)", "verdict"};

std::vector<std::vector<std::string>> overall_rows(const BuildsComparison& c) {
  std::vector<std::vector<std::string>> rows = {kHeader};
  for (const auto& m : c.overall)
    rows.push_back(row("(all)", "(all)", m, c.options));
  return rows;
}

std::vector<std::vector<std::string>> pair_rows(const BuildsComparison& c) {
  std::vector<std::vector<std::string>> rows = {kHeader};
  for (const auto& pair : c.pairs) {
    bool first = true;
    for (const auto& m : pair.measures) {
      rows.push_back(row(first ? pair.problem : "", first ? pair.solver_label : "", m, c.options));
      first = false;
    }
  }
  return rows;
}

std::vector<std::string> time_regressions(const BuildsComparison& c) {
  std::vector<std::string> lines;
  for (const auto& m : c.overall)
    if (m.regression)
      lines.push_back("all trials: " + m.measure + " x" + format_value(m.ratio, 4) + " " +
                      interval_text(m) + " (p Holm " + format_value(m.p_adjusted, 3) + ")");
  for (const auto& pair : c.pairs)
    for (const auto& m : pair.measures)
      if (m.regression)
        lines.push_back(pair.problem + " / " + pair.solver_label + ": " + m.measure + " x" +
                        format_value(m.ratio, 4) + " " + interval_text(m) + " (p Holm " +
                        format_value(m.p_adjusted, 3) + ")");
  return lines;
}

std::vector<std::string> quality_regressions(const BuildsComparison& c) {
  std::vector<std::string> lines;
  for (const auto& pair : c.quality.pairs) {
    if (pair.failure_regression)
      lines.push_back(pair.problem + " / " + pair.solver_label + ": failed or infeasible trials " +
                      std::to_string(pair.base_failures) + " -> " +
                      std::to_string(pair.new_failures));
    for (const auto& m : pair.measures)
      if (m.kind == MeasureKind::quality && m.regression)
        lines.push_back(pair.problem + " / " + pair.solver_label + ": " + m.measure + " " +
                        format_value(m.base_median, 6) + " -> " + format_value(m.new_median, 6) +
                        " (p Holm " + format_value(m.p_adjusted, 3) + ")");
  }
  return lines;
}

std::string summary_lines(const BuildsComparison& c) {
  std::ostringstream out;
  out << "OLD " << c.old_source << "\nNEW " << c.new_source << "\n"
      << c.trials << " trials, each run by both builds back to back on one core (" << c.old_first
      << " with OLD first, " << c.trials - c.old_first << " with NEW first)\n"
      << "quality: " << c.identical_trials << " of " << c.trials
      << " trials identical bit for bit (best f, best x, evaluations, trace)\n"
      << "time: ratio NEW / OLD per trial; Hodges-Lehmann estimate with its "
      << format_value(100 * c.options.confidence, 3)
      << " % interval, Wilcoxon signed-rank p, Holm-corrected at alpha "
      << format_value(c.options.alpha, 3) << "; a regression above a ratio of "
      << format_value(c.options.time_ratio, 4) << "\n";
  return out.str();
}

std::string verdict_line(const BuildsComparison& c) {
  const std::size_t count = c.regressions();
  if (count > 0) return std::to_string(count) + (count == 1 ? " regression" : " regressions");
  if (exit_status(c) == kCompareInconclusive)
    return "inconclusive: no regression found, but too few trials to tell";
  return "no regression";
}

nlohmann::json measure_json(const PairedMeasure& m, const BuildsOptions& options) {
  const auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  return {{"measure", m.measure},
          {"trials", m.test.n},
          {"nonzero", m.test.nonzero},
          {"w_plus", m.test.w_plus},
          {"exact", m.test.exact},
          {"p", m.test.p_value},
          {"p_holm", m.p_adjusted},
          {"ratio", number(m.ratio)},
          {"lower", number(m.lower)},
          {"upper", number(m.upper)},
          {"confidence", m.test.confidence},
          {"significant", m.significant},
          {"regression", m.regression},
          {"underpowered", m.underpowered},
          {"verdict", verdict(m, options)}};
}

}  // namespace

void BuildsOptions::validate() const {
  if (!(alpha > 0.0 && alpha < 1.0))
    throw std::invalid_argument("compare-builds: alpha is " + format_value(alpha, 6) +
                                "; expected a level in (0, 1), such as 0.05");
  if (!(time_ratio >= 1.0) || !std::isfinite(time_ratio))
    throw std::invalid_argument("compare-builds: time_ratio is " + format_value(time_ratio, 6) +
                                "; expected a finite ratio >= 1, such as 1.02");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("compare-builds: confidence is " + format_value(confidence, 6) +
                                "; expected a level in (0, 1), such as 0.95");
}

std::size_t BuildsComparison::regressions() const {
  std::size_t count = 0;
  for (const auto& pair : quality.pairs) {
    count += pair.failure_regression ? 1 : 0;
    for (const auto& m : pair.measures)
      count += m.kind == MeasureKind::quality && m.regression ? 1 : 0;
  }
  for (const auto& m : overall)
    count += m.regression ? 1 : 0;
  for (const auto& pair : pairs)
    for (const auto& m : pair.measures)
      count += m.regression ? 1 : 0;
  return count;
}

int exit_status(const BuildsComparison& c) {
  if (c.regressions() > 0) return kCompareRegression;
  const bool underpowered = std::any_of(c.overall.begin(), c.overall.end(),
                                        [](const PairedMeasure& m) { return m.underpowered; });
  if (underpowered || c.quality.inconclusive()) return kCompareInconclusive;
  return kCompareNoRegression;
}

BuildsComparison compare_builds(const campaign::ResultSet& old_results,
                                const campaign::ResultSet& new_results,
                                const std::vector<bool>& old_first, const BuildsOptions& options,
                                std::string old_source, std::string new_source) {
  options.validate();
  if (old_results.trials.size() != new_results.trials.size())
    throw CompareInputError("compare-builds: OLD has " + std::to_string(old_results.trials.size()) +
                            " trials and NEW " + std::to_string(new_results.trials.size()) +
                            "; expected the same trials");
  BuildsComparison c;
  c.old_source = std::move(old_source);
  c.new_source = std::move(new_source);
  c.options = options;
  c.trials = old_results.trials.size();
  c.old_first = static_cast<std::size_t>(std::count(old_first.begin(), old_first.end(), true));

  // Quality as compare judges it; its times are left out (the sets carry no conditions, and the
  // paired verdicts below replace them).
  campaign::ResultSet old_quality = old_results, new_quality = new_results;
  old_quality.conditions = new_quality.conditions = {};
  CompareOptions quality_options;
  quality_options.alpha = options.alpha;
  quality_options.tie_tolerance = options.tie_tolerance;
  c.quality =
      compare_results(old_quality, new_quality, quality_options, c.old_source, c.new_source);
  for (const auto& pair : c.quality.pairs)
    c.identical_trials += pair.identical_trials;

  std::vector<std::size_t> all(c.trials);
  for (std::size_t i = 0; i < c.trials; ++i)
    all[i] = i;
  for (const char* measure : kMeasures) {
    c.overall.push_back(
        paired_measure(measure, log_ratios(old_results, new_results, all, measure), options));
    // Four overall tests: the smallest p of n trials is 2 / 2^n before Holm.
    c.overall.back().underpowered =
        4.0 * signed_rank_minimum_p(c.overall.back().test.nonzero) > options.alpha &&
        c.overall.back().test.nonzero > 0;
  }
  std::vector<PairedMeasure*> family;
  for (auto& m : c.overall)
    family.push_back(&m);
  decide(family, options);

  // Per (problem, solver label), in the campaign's order of first appearance.
  std::map<std::pair<std::string, std::string>, std::size_t> index_of;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < c.trials; ++i) {
    const auto& trial = old_results.trials[i];
    const auto key = std::make_pair(trial.problem(), trial.label);
    const auto [found, added] = index_of.try_emplace(key, c.pairs.size());
    if (added) {
      c.pairs.push_back({key.first, key.second, {}});
      members.emplace_back();
    }
    members[found->second].push_back(i);
  }
  family.clear();
  for (std::size_t p = 0; p < c.pairs.size(); ++p)
    for (const char* measure : kMeasures)
      c.pairs[p].measures.push_back(paired_measure(
          measure, log_ratios(old_results, new_results, members[p], measure), options));
  for (auto& pair : c.pairs)
    for (auto& m : pair.measures)
      family.push_back(&m);
  decide(family, options);
  return c;
}

std::string format_text(const BuildsComparison& c) {
  std::string out = summary_lines(c) + "\nall trials:\n" + align_columns(overall_rows(c)) +
                    "\nper problem and solver:\n" + align_columns(pair_rows(c));
  const auto quality = quality_regressions(c);
  const auto times = time_regressions(c);
  out += "\n" + verdict_line(c) + (quality.empty() && times.empty() ? "\n" : ":\n");
  for (const auto& line : quality)
    out += "  " + line + "\n";
  for (const auto& line : times)
    out += "  " + line + "\n";
  return out;
}

std::string format_markdown(const BuildsComparison& c) {
  std::string out = "# gfobench compare-builds\n\n";
  std::istringstream summary(summary_lines(c));
  for (std::string line; std::getline(summary, line);)
    out += "- " + line + "\n";
  std::string verdict_text = verdict_line(c);
  verdict_text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(verdict_text[0])));
  const auto quality = quality_regressions(c);
  const auto times = time_regressions(c);
  out += "\n**" + verdict_text + (quality.empty() && times.empty() ? ".**\n\n" : ":**\n\n");
  for (const auto& line : quality)
    out += "- " + line + "\n";
  for (const auto& line : times)
    out += "- " + line + "\n";
  out += "\n";
  out += markdown_table(overall_rows(c), 3, 7);
  out += "\n";
  out += markdown_table(pair_rows(c), 3, 7);
  return out;
}

nlohmann::json to_json(const BuildsComparison& c) {
  nlohmann::json overall = nlohmann::json::array();
  for (const auto& m : c.overall)
    overall.push_back(measure_json(m, c.options));
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& pair : c.pairs) {
    nlohmann::json measures = nlohmann::json::array();
    for (const auto& m : pair.measures)
      measures.push_back(measure_json(m, c.options));
    pairs.push_back(
        {{"problem", pair.problem}, {"solver", pair.solver_label}, {"measures", measures}});
  }
  const int status = exit_status(c);
  return {{"old", c.old_source},
          {"new", c.new_source},
          {"trials", c.trials},
          {"old_first", c.old_first},
          {"identical_trials", c.identical_trials},
          {"alpha", c.options.alpha},
          {"time_ratio", c.options.time_ratio},
          {"confidence", c.options.confidence},
          {"regressions", c.regressions()},
          {"quality", to_json(c.quality)},
          {"overall", overall},
          {"pairs", pairs},
          {"status", status == kCompareRegression     ? "regression"
                     : status == kCompareInconclusive ? "inconclusive"
                                                      : "no regression"},
          {"exit_status", status}};
}

}  // namespace gfo::report
