// COCO's view of a campaign on BBOB problems with relative targets (campaign/analysis.hpp's
// analyze_bbob): per dimension the runtime ECDF over all functions, per function group and
// dimension one ECDF (x: evaluations / D), per function ERT / D against D at the final
// precision (solid) and the first at or below 10 (dashed). The BBOB problems (instances) it
// pools then get no part of their own (a note says so).
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <gfo/common/format.hpp>
#include <gfo/problems/bbob.hpp>
#include <gfo/problems/registry.hpp>

#include "report/sections/sections.hpp"

namespace gfo::report::detail {
namespace {

// Evaluations per variable from 1/D to budget/D, about `count` of them evenly spaced in log
// scale: the x axis of COCO's runtime ECDFs.
std::vector<double> per_dimension_grid(std::uint64_t budget, std::size_t dimension,
                                       int count = 150) {
  const double low = 1.0 / static_cast<double>(dimension);
  const double high = std::max(static_cast<double>(budget) / static_cast<double>(dimension), 1.0);
  std::vector<double> grid;
  for (int i = 0; i < count; ++i)
    grid.push_back(low * std::pow(high / low, static_cast<double>(i) / (count - 1)));
  return grid;
}

std::string precision_text(double precision) {
  const double exponent = std::log10(precision);
  if (std::abs(exponent - std::round(exponent)) < 1e-9)
    return "1e" + std::to_string(static_cast<int>(std::round(exponent)));
  return format_real(precision);
}

// Wide enough that the plot keeps its width beside a legend of two columns.
int bbob_plot_width(std::size_t series) {
  return series > 12 ? 900 : 640;
}

// How far the BBOB runtime ECDFs go beyond the budget, carried on by simulated restarts.
constexpr std::uint64_t kBeyondBudget = 100;

// COCO's runtime ECDF of every solver over `functions` in dimension `dimension`, to
// kBeyondBudget times the budget, which a dashed line marks.
std::string bbob_ecdf_plot(ReportContext& context, const campaign::BbobAnalysis& bbob,
                           const std::vector<int>& functions, std::size_t dimension,
                           std::uint64_t budget, const std::string& name,
                           const std::string& title) {
  const auto grid = per_dimension_grid(budget * kBeyondBudget, dimension, 200);
  std::ostringstream data;
  std::vector<std::string> labels;
  for (const auto& solver : bbob.solvers) {
    const auto shares = bbob.runtime_ecdf(solver, dimension, functions, grid);
    if (shares.empty() || std::isnan(shares.front())) continue;
    labels.push_back(solver);
    data << "# " << printable_text(solver) << "\n";
    for (std::size_t i = 0; i < grid.size(); ++i)
      data << gnuplot_number(grid[i]) << ' ' << gnuplot_number(shares[i]) << '\n';
    data << "\n\n";
  }
  if (labels.empty()) return "";
  std::string script =
      std::string("set logscale x\n") + log_x_labels(grid.front(), grid.back()) +
      "set grid\nset key outside right top\nset yrange [0:1.02]\n" +
      "set xlabel 'evaluations / dimension (dashed: the budget)'\nset ylabel " +
      gnuplot_string("share of (function, target) pairs, " +
                     std::to_string(bbob.precisions.size()) + " targets") +
      "\nset arrow from " + gnuplot_number(static_cast<double>(budget) / dimension) +
      ", graph 0 to " + gnuplot_number(static_cast<double>(budget) / dimension) +
      ", graph 1 nohead dashtype 2 lc rgb 'gray40'\nset title " + gnuplot_string(title) + "\nplot ";
  for (std::size_t i = 0; i < labels.size(); ++i)
    script += (i ? ", " : "") + std::string("datafile index ") + std::to_string(i) +
              " using 1:2 with steps lw 2" + gnuplot_style(context.series(labels[i])) + " title " +
              gnuplot_string(labels[i]);
  return context.plot(name, data.str(), script + "\n", bbob_plot_width(labels.size()), 420);
}

// ERT / D against D for one function: per solver, at the easy and the final precision.
std::string bbob_ert_plot(ReportContext& context, const campaign::BbobAnalysis& bbob, int function,
                          std::size_t easy, std::size_t final, const std::string& name) {
  std::ostringstream data;
  std::vector<std::string> labels;
  bool any = false;
  for (const auto& solver : bbob.solvers) {
    labels.push_back(solver);
    data << "# " << printable_text(solver) << ": D, ERT/D at "
         << printable_text(precision_text(bbob.precisions[easy])) << " and "
         << printable_text(precision_text(bbob.precisions[final])) << "\n";
    for (const std::size_t dimension : bbob.dimensions) {
      const auto* sample = bbob.find(solver, function, dimension);
      const double d = static_cast<double>(dimension);
      const auto value = [&](std::size_t t) {
        if (sample == nullptr || !(*sample)[t].ert) return kInfinity;
        any = true;
        return *(*sample)[t].ert / d;
      };
      data << dimension << ' ' << gnuplot_number(value(easy)) << ' ' << gnuplot_number(value(final))
           << '\n';
    }
    data << "\n\n";
  }
  std::string title = "f" + std::to_string(function) + " " + bbob_function_info(function).name +
                      ": ERT / D (solid: df " + precision_text(bbob.precisions[final]) +
                      ", dashed: df " + precision_text(bbob.precisions[easy]) + ")";
  std::string script =
      std::string("set logscale xy\nset grid\nset key outside right top\n") + "set xtics (";
  for (std::size_t i = 0; i < bbob.dimensions.size(); ++i)
    script += (i ? ", " : "") + std::to_string(bbob.dimensions[i]);
  script += ")\nset xrange [" + gnuplot_number(bbob.dimensions.front() / 1.2) + ":" +
            gnuplot_number(bbob.dimensions.back() * 1.2) + "]\n";
  script += "set xlabel 'dimension'\nset ylabel 'ERT / dimension'\nset title " +
            gnuplot_string(title) + "\n";
  if (!any)
    script += "set yrange [1:10]\nset label 1 'no target reached' at graph 0.5, 0.5 center\n";
  script += "plot ";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    // The solver's colour of every plot; its dash as the point type (the dashes tell the
    // precisions apart here).
    const SeriesStyle style = context.series(labels[i]);
    const std::string color = " lc rgb '" + style.colour + "'";
    const std::string point =
        " pt " + std::to_string(std::array{7, 5, 9, 13}[(style.dash - 1) % 4]);
    script += (i ? ", " : "") + std::string("datafile index ") + std::to_string(i) +
              " using 1:3 with linespoints lw 2" + point + color + " title " +
              gnuplot_string(labels[i]) + ", datafile index " + std::to_string(i) +
              " using 1:2 with linespoints dt 2 pt 6" + color + " notitle";
  }
  return context.plot(name, data.str(), script + "\n", bbob_plot_width(labels.size()), 420);
}

// The BBOB section: COCO's views first (ECDFs per dimension over every function and per
// function group, ERT / D against D per function).
std::string bbob_view(ReportContext& context, const campaign::BbobAnalysis& bbob,
                      const campaign::CampaignSpec& spec) {
  std::string body = "<h2 id=\"bbob\">COCO's BBOB view</h2>\n<p>" +
                     std::to_string(bbob.functions.size()) + " functions in dimensions ";
  for (std::size_t i = 0; i < bbob.dimensions.size(); ++i)
    body += (i ? ", " : "") + std::to_string(bbob.dimensions[i]);
  body += "; " + std::to_string(bbob.precisions.size()) + " targets f_opt + df, df from " +
          html(precision_text(bbob.precisions.front())) + " to " +
          html(precision_text(bbob.precisions.back())) +
          ". Runtime ECDFs, as COCO draws them: per (function, target) pair, the trials of "
          "every instance and repetition give at least " +
          std::to_string(campaign::kSimulatedRuntimes) +
          " simulated runtimes (a trial that never reached the target is followed by others "
          "drawn at random, its evaluations added, until one reached it); the curve is the "
          "share of them within x evaluations per variable, averaged over the pairs. Up to the "
          "budget (dashed) it is the share of trials that reached the target by then, when "
          "every trial ran the whole budget; beyond it, the restarts carry it on. ERT: "
          "evaluations of every trial until it "
          "reached the target (all of them when it never did), divided by the trials that "
          "reached it.</p>\n";
  body += "<h3>Runtime ECDFs over all functions</h3>\n";
  for (const std::size_t dimension : bbob.dimensions) {
    const std::string d = std::to_string(dimension);
    const std::uint64_t budget = campaign::trial_budget(spec, dimension);
    const std::string plot =
        bbob_ecdf_plot(context, bbob, bbob.functions, dimension, budget, "bbob-ecdf-all-" + d + "d",
                       "all functions, " + d + "-D");
    if (!plot.empty()) body += figure_html(plot, "runtime ECDF over all functions, " + d + "-D");
  }
  body += "<h3>Runtime ECDFs per function group</h3>\n";
  for (const auto& group : campaign::bbob_function_groups()) {
    std::vector<int> present;
    for (const int f : group.functions)
      if (std::find(bbob.functions.begin(), bbob.functions.end(), f) != bbob.functions.end())
        present.push_back(f);
    if (present.empty()) continue;
    for (const std::size_t dimension : bbob.dimensions) {
      const std::string d = std::to_string(dimension);
      const std::string plot =
          bbob_ecdf_plot(context, bbob, present, dimension, campaign::trial_budget(spec, dimension),
                         "bbob-ecdf-" + group.name + "-" + d + "d", group.title + ", " + d + "-D");
      if (!plot.empty()) body += figure_html(plot, group.title + ", " + d + "-D");
    }
  }
  // The final precision and the easy one COCO's scaling figures also show (10 when listed).
  const std::size_t final = bbob.precisions.size() - 1;
  std::size_t easy = 0;
  for (std::size_t t = 0; t < bbob.precisions.size(); ++t)
    if (bbob.precisions[t] <= 10.0) {
      easy = t;
      break;
    }
  body += "<h3>ERT / dimension against dimension</h3>\n";
  for (const int function : bbob.functions) {
    const std::string f = std::to_string(function);
    // Appended rather than "f" + f + ...: GCC 12 warns falsely (-Wstringop-overflow) there.
    std::string caption = "f";
    caption.append(f).append(": ERT / D against D");
    body +=
        figure_html(bbob_ert_plot(context, bbob, function, easy, final, "bbob-ert-f" + f), caption);
  }
  return body;
}

}  // namespace

PageSection bbob_section() {
  return {"bbob", [](ReportContext& context, HtmlWriter& page) {
            const auto bbob = campaign::analyze_bbob(context.results(), context.analysis());
            if (!bbob) return;
            // A BBOB campaign's problems are instances: COCO's view pools them per function, and
            // replaces their parts (hundreds of instances would give hundreds of plots).
            page.html(bbob_view(context, *bbob, context.results().campaign));
            std::size_t pooled = 0;
            for (const auto& group : context.analysis().groups)
              if (suite_problem_key(group.problem, "bbob") &&
                  group.targets.size() == bbob->precisions.size() &&
                  !context.shown_elsewhere(group.problem)) {
                context.show_elsewhere(group.problem);
                ++pooled;
              }
            context.note(std::to_string(pooled) +
                         " BBOB problems are shown in COCO's view only, without sections of "
                         "their own (summary.csv has every number)");
          }};
}

}  // namespace gfo::report::detail
