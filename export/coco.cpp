// COCO's format, as COCO's bbob logger writes it (data format "bbob-new2"): see export.hpp.
#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <stdexcept>

#include "export/export_internal.hpp"

namespace gfo::data_export {

namespace {

using detail::printf_text;
using detail::ProblemInfo;

constexpr double kPrecision = 1e-8;   // COCO's smallest target, and its info files' Precision
constexpr int kTargetsPerDecade = 5;  // its log grid of .dat triggers
constexpr int kEvaluationsPerDecade = 20;
constexpr std::uint64_t kBaseEvaluations[] = {1, 2, 5};  // times D times 10^j: .tdat triggers
constexpr const char* kCocoVersion = "2.6.3";

std::string header(double f_opt) {
  return printf_text(
      "%% f evaluations | g evaluations | best noise-free fitness - Fopt (%13.12e) + sum g_i+ | "
      "measured fitness | best measured fitness or single-digit g-values | x1 | x2...\n",
      f_opt);
}

std::string line(std::uint64_t evaluations, double best_f, double measured_f, double f_opt) {
  return printf_text("%llu %llu %+10.9e %+10.9e %+10.9e\n",
                     static_cast<unsigned long long>(evaluations), 0ULL, best_f - f_opt, measured_f,
                     best_f);
}

// COCO's log-grid trigger: the exponent ceil(5 log10 max(P, precision)) of a precision
// P = f - f_opt >= 0 (P = 0 counts as precision / 10).
int target_exponent(double precision) {
  const double verified = precision == 0.0         ? kPrecision / 10.0
                          : precision < kPrecision ? kPrecision
                                                   : precision;
  return static_cast<int>(std::ceil(std::log10(verified) * kTargetsPerDecade));
}

// The evaluation numbers at which COCO's logger writes a .tdat line, up to `last`, ascending:
// floor(10^(i/20)) for i >= 0 and D * b * 10^j for b in {1, 2, 5}, j >= 0.
std::vector<std::uint64_t> evaluation_triggers(std::size_t dimension, std::uint64_t last) {
  std::vector<std::uint64_t> triggers;
  for (int i = 0;; ++i) {
    const auto value = static_cast<std::uint64_t>(
        std::floor(std::pow(10.0, static_cast<double>(i) / kEvaluationsPerDecade)));
    if (value > last) break;
    triggers.push_back(value);
  }
  for (double scale = 1.0;; scale *= 10.0) {
    bool any = false;
    for (const std::uint64_t base : kBaseEvaluations) {
      const double value = scale * static_cast<double>(dimension) * static_cast<double>(base);
      if (value <= static_cast<double>(last)) {
        triggers.push_back(static_cast<std::uint64_t>(value));
        any = true;
      }
    }
    if (!any) break;
  }
  std::sort(triggers.begin(), triggers.end());
  triggers.erase(std::unique(triggers.begin(), triggers.end()), triggers.end());
  return triggers;
}

struct RunFiles {
  std::string dat, tdat;
};

RunFiles run_files(const campaign::Trial& trial, double f_opt, std::size_t dimension) {
  const RunResult& run = trial.run;
  // COCO's best value is max(f, f_opt): rounding never puts it below the optimum.
  const auto best_at = [&](std::size_t i) { return std::max(run.trace[i].best_f, f_opt); };
  RunFiles files;
  files.dat = header(f_opt);
  files.tdat = header(f_opt);
  int exponent = INT_MAX;
  for (std::size_t i = 0; i < run.trace.size(); ++i) {
    const double best = best_at(i);
    // The first evaluation is always written and does not move the trigger, as in COCO.
    bool write = run.trace[i].evaluation == 1;
    if (!write) {
      const int current = target_exponent(best - f_opt);
      if (current < exponent) {
        exponent = current;
        write = true;
      }
    }
    if (write) files.dat += line(run.trace[i].evaluation, best, best, f_opt);
  }
  std::size_t point = 0;  // the trace point in force at the trigger
  bool wrote_last = false;
  for (const std::uint64_t evaluation : evaluation_triggers(dimension, run.evaluations)) {
    while (point + 1 < run.trace.size() && run.trace[point + 1].evaluation <= evaluation)
      ++point;
    if (run.trace[point].evaluation > evaluation) continue;  // nothing finite yet
    files.tdat += line(evaluation, best_at(point), best_at(point), f_opt);
    wrote_last = evaluation == run.evaluations;
  }
  if (!wrote_last) {
    const double best = best_at(run.trace.size() - 1);
    files.tdat += line(run.evaluations, best, best, f_opt);
  }
  return files;
}

// A label as the value of the .info header's algId = '...': cocopp reads the header as
// key = value pairs split at commas and quotes, so a quote, comma or '=' in a label would end the
// value and start a field of its own ("x', funcId = 99" would set funcId). They become '_'.
std::string info_value(const std::string& label) {
  std::string value = label;
  for (char& c : value)
    if (c == '\'' || c == ',' || c == '=' || c == '%' || c == '\\') c = '_';
  return value;
}

}  // namespace

ExportOutput export_coco(const campaign::ResultSet& results, const std::filesystem::path& out_dir) {
  ExportOutput output;
  check_folder_names(results);
  detail::Grouped grouped = detail::group_trials(results, true);
  output.notes = std::move(grouped.notes);
  if (grouped.scenarios.empty())
    throw std::invalid_argument("no trial can be exported in COCO's format (" +
                                std::to_string(results.trials.size()) +
                                " trials; see the notes); expected trials on BBOB problems "
                                "(bbob-fF-D) with a trace");
  std::map<std::pair<std::size_t, int>, std::string> info_files;  // (label, F) -> text
  for (const auto& [key, scenario] : grouped.scenarios) {
    const auto& [label_index, function, dimension] = key;
    const std::filesystem::path folder = out_dir / folder_name(scenario.label);
    const std::string f = std::to_string(function);
    const std::string stem = "data_f" + f + "/bbobexp_f" + f + "_DIM" + std::to_string(dimension);
    std::string& info = info_files[{label_index, function}];
    if (!info.empty()) info += "\n";
    info += "suite = 'bbob', funcId = " + f + ", DIM = " + std::to_string(dimension) +
            ", Precision = " + printf_text("%.3e", kPrecision) + ", algId = '" +
            info_value(scenario.label) + "', coco_version = '" + kCocoVersion +
            "', logger = 'bbob', data_format = 'bbob-new2'\n%\n" + stem + ".dat";
    std::string dat, tdat, headers;
    for (const auto& [trial, problem] : scenario.runs) {
      const double f_opt = *problem->f_opt;
      const RunFiles files = run_files(*trial, f_opt, dimension);
      dat += files.dat;
      tdat += files.tdat;
      headers += header(f_opt);
      const double best = std::max(trial->run.trace.back().best_f, f_opt);
      info += ", " + std::to_string(problem->instance) + ":" +
              std::to_string(trial->run.evaluations) + "|" + printf_text("%.1e", best - f_opt);
      ++output.runs;
    }
    detail::write(folder / (stem + ".dat"), dat, output);
    detail::write(folder / (stem + ".tdat"), tdat, output);
    detail::write(folder / (stem + ".rdat"), headers, output);
    detail::write(folder / (stem + ".mdat"), headers, output);
  }
  for (const auto& [key, text] : info_files)
    detail::write(out_dir / folder_name(grouped.labels[key.first]) /
                      ("bbobexp_f" + std::to_string(key.second) + ".info"),
                  text + "\n", output);
  return output;
}

}  // namespace gfo::data_export
