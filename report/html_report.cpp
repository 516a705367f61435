#include <gfo/report/html_report.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <gfo/campaign/analysis.hpp>
#include <gfo/campaign/machine.hpp>
#include <gfo/campaign/statistics.hpp>
#include <gfo/common/files.hpp>
#include <gfo/problems/bbob.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/problems/robot_apr20.hpp>
#include <gfo/report/gnuplot.hpp>
#include <gfo/report/value_format.hpp>

namespace gfo::report {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
using Trials = std::vector<const campaign::Trial*>;

std::string html(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string slug(std::string_view text) {
  std::string out;
  for (char c : text)
    out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

// Evaluation counts from 1 to budget, about `count` of them evenly spaced in log scale.
std::vector<std::uint64_t> log_grid(std::uint64_t budget, int count = 80) {
  std::vector<std::uint64_t> grid;
  for (int i = 0; i < count; ++i) {
    const double e = std::pow(static_cast<double>(std::max<std::uint64_t>(budget, 1)),
                              static_cast<double>(i) / (count - 1));
    const auto rounded = static_cast<std::uint64_t>(std::llround(e));
    if (grid.empty() || rounded > grid.back()) grid.push_back(rounded);
  }
  return grid;
}

// Best value so far after `evaluation` evaluations, from the trace of improvements.
double best_so_far(const RunResult& run, std::uint64_t evaluation) {
  double best = kInfinity;
  for (const auto& point : run.trace) {
    if (point.evaluation > evaluation) break;
    best = point.best_f;
  }
  return best;
}

// The problems, solvers and trials of the analysis in its order (campaign order, then the
// others), and the analysis every table and figure reads its statistics from.
struct Layout {
  campaign::Analysis analysis;
  std::vector<std::string> problems;
  std::vector<std::string> solvers;
  std::map<std::pair<std::string, std::string>, Trials> trials;
  std::map<std::string, SeriesStyle> series;  // label -> its colour and dash, in every plot
  std::map<std::string, std::string> styles;  // label -> gnuplot_style of series
};

Layout layout_of(const campaign::ResultSet& results) {
  Layout layout;
  layout.analysis = campaign::analyze(results);
  layout.problems = layout.analysis.problems;
  layout.solvers = layout.analysis.solvers;
  const std::vector<SeriesStyle> styles = solver_styles(layout.solvers);
  for (std::size_t i = 0; i < layout.solvers.size(); ++i) {
    layout.series[layout.solvers[i]] = styles[i];
    layout.styles[layout.solvers[i]] = gnuplot_style(styles[i]);
  }
  for (const auto& group : layout.analysis.groups)
    layout.trials[{group.problem, group.solver}] = group.trials;
  return layout;
}

class Plotter {
 public:
  Plotter(const ReportOptions& options, ReportOutput& output)
      : options_(options), output_(output) {}

  // Writes name.dat and name.gp (the terminal and output lines are added here) and runs it.
  std::string plot(const std::string& name, const std::string& data, const std::string& script,
                   int width = 900, int height = 560) {
    const auto dir = options_.out_dir;
    write_file_atomically(dir / (name + ".dat"), data);
    std::string full =
        "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
        " noenhanced font 'DejaVu Sans,10'\n" + "set output " + gnuplot_string(name + ".png") +
        "\n" + "datafile = " + gnuplot_string(name + ".dat") + "\n" + script + "\nunset output\n";
    write_file_atomically(dir / (name + ".gp"), full);
    run_gnuplot(dir / (name + ".gp"), options_.gnuplot);
    output_.images.push_back(dir / (name + ".png"));
    return name + ".png";
  }

 private:
  const ReportOptions& options_;
  ReportOutput& output_;
};

std::string image(const std::string& file, const std::string& alt) {
  return "<figure><img src=\"" + html(file) + "\" alt=\"" + html(alt) + "\"><figcaption>" +
         html(alt) + "</figcaption></figure>\n";
}

std::string convergence_plot(Plotter& plotter, const Layout& layout, const std::string& problem,
                             std::uint64_t budget, const std::string& name) {
  const auto grid = log_grid(budget);
  std::ostringstream data;
  bool all_positive = true;
  std::vector<std::string> labels;
  for (const auto& solver : layout.solvers) {
    const auto found = layout.trials.find({problem, solver});
    if (found == layout.trials.end()) continue;
    labels.push_back(solver);
    data << "# " << printable_text(solver) << "\n";
    for (std::uint64_t e : grid) {
      std::vector<double> values;
      for (const auto* trial : found->second)
        values.push_back(best_so_far(trial->run, e));
      const campaign::Quartiles quartiles = campaign::quartiles(std::move(values));
      const double q1 = quartiles.q1, q2 = quartiles.median, q3 = quartiles.q3;
      for (double v : {q1, q2, q3})
        if (std::isfinite(v) && v <= 0.0) all_positive = false;
      data << e << ' ' << gnuplot_number(q1) << ' ' << gnuplot_number(q2) << ' '
           << gnuplot_number(q3) << '\n';
    }
    data << "\n\n";
  }
  std::string script =
      std::string("set logscale x\nset grid\nset key outside right top\n") +
      "set xrange [1:" + std::to_string(std::max<std::uint64_t>(budget, 2)) + "]\n" +
      "set xlabel 'evaluations'\nset ylabel " +
      gnuplot_string(all_positive ? "best value so far (log scale)" : "best value so far") +
      "\nset title " + gnuplot_string(problem + ": median and quartiles of the best value") + "\n";
  if (all_positive) script += "set logscale y\n";
  std::string plots;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::string& color = layout.styles.at(labels[i]);
    plots += (plots.empty() ? "" : ", ") + std::string("datafile index ") + std::to_string(i) +
             " using 1:2:4 with filledcurves fs transparent solid 0.15 noborder" + color +
             " notitle, datafile index " + std::to_string(i) + " using 1:3 with lines lw 2" +
             color + " title " + gnuplot_string(labels[i]);
  }
  if (const auto robot_case = robot_apr20_case_of(problem)) {
    const double published = robot_apr20_table2_fav(*robot_case);
    if (std::isfinite(published))
      plots += ", " + gnuplot_number(published) + " with lines dt 2 lw 3 lc rgb '#8B0000' title " +
               gnuplot_string("paper, Table 2: fav = " + format_real(published) + " N");
  }
  script += "plot " + plots + "\n";
  return plotter.plot(name, data.str(), script);
}

// Share of (trial, target) pairs solved after e evaluations, per solver, over `problems`.
std::string ecdf_plot(Plotter& plotter, const Layout& layout,
                      const std::vector<std::string>& problems, std::uint64_t budget,
                      const std::string& name, const std::string& title) {
  const auto grid = log_grid(budget, 120);
  std::ostringstream data;
  std::vector<std::string> labels;
  for (const auto& solver : layout.solvers) {
    std::vector<double> hits;  // +infinity when never
    for (const auto& problem : problems) {
      const campaign::GroupAnalysis* group = layout.analysis.find(problem, solver);
      if (!group) continue;
      for (const auto& target : group->targets)
        hits.insert(hits.end(), target.evaluations.values.begin(), target.evaluations.values.end());
    }
    if (hits.empty()) continue;
    std::sort(hits.begin(), hits.end());
    labels.push_back(solver);
    data << "# " << printable_text(solver) << "\n";
    for (std::uint64_t e : grid) {
      const auto solved =
          std::upper_bound(hits.begin(), hits.end(), static_cast<double>(e)) - hits.begin();
      data << e << ' ' << static_cast<double>(solved) / static_cast<double>(hits.size()) << '\n';
    }
    data << "\n\n";
  }
  if (labels.empty()) return "";
  std::string script =
      std::string("set logscale x\nset grid\nset key outside right top\nset yrange [0:1.02]\n") +
      "set xrange [1:" + std::to_string(std::max<std::uint64_t>(budget, 2)) + "]\n" +
      "set xlabel 'evaluations'\nset ylabel 'share of (trial, target) pairs solved'\nset title " +
      gnuplot_string(title) + "\nplot ";
  for (std::size_t i = 0; i < labels.size(); ++i)
    script += (i ? ", " : "") + std::string("datafile index ") + std::to_string(i) +
              " using 1:2 with steps lw 2" + layout.styles.at(labels[i]) + " title " +
              gnuplot_string(labels[i]);
  return plotter.plot(name, data.str(), script + "\n");
}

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

// A solver's style in this report; a label the layout lacks gets its own (solver_style).
SeriesStyle series_of(const Layout& layout, const std::string& label) {
  const auto found = layout.series.find(label);
  return found != layout.series.end() ? found->second : solver_style(label);
}

// Wide enough that the plot keeps its width beside a legend of two columns.
int bbob_plot_width(std::size_t series) {
  return series > 12 ? 900 : 640;
}

// How far the BBOB runtime ECDFs go beyond the budget, carried on by simulated restarts.
constexpr std::uint64_t kBeyondBudget = 100;

// COCO's runtime ECDF of every solver over `functions` in dimension `dimension`, to
// kBeyondBudget times the budget, which a dashed line marks.
std::string bbob_ecdf_plot(Plotter& plotter, const Layout& layout,
                           const campaign::BbobAnalysis& bbob, const std::vector<int>& functions,
                           std::size_t dimension, std::uint64_t budget, const std::string& name,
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
      std::string("set logscale x\nset grid\nset key outside right top\nset yrange [0:1.02]\n") +
      "set xlabel 'evaluations / dimension (dashed: the budget)'\nset ylabel " +
      gnuplot_string("share of (function, target) pairs, " +
                     std::to_string(bbob.precisions.size()) + " targets") +
      "\nset arrow from " + gnuplot_number(static_cast<double>(budget) / dimension) +
      ", graph 0 to " + gnuplot_number(static_cast<double>(budget) / dimension) +
      ", graph 1 nohead dashtype 2 lc rgb 'gray40'\nset title " + gnuplot_string(title) + "\nplot ";
  for (std::size_t i = 0; i < labels.size(); ++i)
    script += (i ? ", " : "") + std::string("datafile index ") + std::to_string(i) +
              " using 1:2 with steps lw 2" + gnuplot_style(series_of(layout, labels[i])) +
              " title " + gnuplot_string(labels[i]);
  return plotter.plot(name, data.str(), script + "\n", bbob_plot_width(labels.size()), 420);
}

// ERT / D against D for one function: per solver, at the easy and the final precision.
std::string bbob_ert_plot(Plotter& plotter, const Layout& layout,
                          const campaign::BbobAnalysis& bbob, int function, std::size_t easy,
                          std::size_t final, const std::string& name) {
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
    const SeriesStyle style = series_of(layout, labels[i]);
    const std::string color = " lc rgb '" + style.colour + "'";
    const std::string point =
        " pt " + std::to_string(std::array{7, 5, 9, 13}[(style.dash - 1) % 4]);
    script += (i ? ", " : "") + std::string("datafile index ") + std::to_string(i) +
              " using 1:3 with linespoints lw 2" + point + color + " title " +
              gnuplot_string(labels[i]) + ", datafile index " + std::to_string(i) +
              " using 1:2 with linespoints dt 2 pt 6" + color + " notitle";
  }
  return plotter.plot(name, data.str(), script + "\n", bbob_plot_width(labels.size()), 420);
}

// The BBOB section: COCO's views first (ECDFs per dimension over every function and per
// function group, ERT / D against D per function).
std::string bbob_section(Plotter& plotter, const Layout& layout, const campaign::BbobAnalysis& bbob,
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
        bbob_ecdf_plot(plotter, layout, bbob, bbob.functions, dimension, budget,
                       "bbob-ecdf-all-" + d + "d", "all functions, " + d + "-D");
    if (!plot.empty()) body += image(plot, "runtime ECDF over all functions, " + d + "-D");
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
      const std::string plot = bbob_ecdf_plot(
          plotter, layout, bbob, present, dimension, campaign::trial_budget(spec, dimension),
          "bbob-ecdf-" + group.name + "-" + d + "d", group.title + ", " + d + "-D");
      if (!plot.empty()) body += image(plot, group.title + ", " + d + "-D");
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
  for (const int function : bbob.functions)
    body += image(bbob_ert_plot(plotter, layout, bbob, function, easy, final,
                                "bbob-ert-f" + std::to_string(function)),
                  "f" + std::to_string(function) + ": ERT / D against D");
  return body;
}

const campaign::Trial* best_trial(const Trials& trials) {
  const campaign::Trial* best = nullptr;
  for (const auto* trial : trials)
    if (!trial->run.best_x.empty() && (!best || trial->run.best_f < best->run.best_f)) best = trial;
  return best;
}

// |F| over the working area as gnuplot grid data (one scan per row of y), and the largest
// finite |F| so far in `largest`.
std::string force_magnitude_data(const std::vector<GridForce>& field, double& largest) {
  std::ostringstream data;
  for (std::size_t i = 0; i < field.size(); ++i) {
    if (i > 0 && field[i].y_m != field[i - 1].y_m) data << '\n';  // one scan per row of y
    const double magnitude = std::hypot(field[i].fx_n, field[i].fy_n);
    if (std::isfinite(magnitude)) largest = std::max(largest, magnitude);
    data << field[i].x_m << ' ' << field[i].y_m << ' ' << gnuplot_number(magnitude) << '\n';
  }
  return data.str();
}

std::string force_field_plot(Plotter& plotter, const RobotApr20Model& model,
                             const campaign::Trial& trial, const std::string& name) {
  double largest = 0.0;
  const std::string data = force_magnitude_data(model.force_field(trial.run.best_x), largest);
  const std::string script =
      "set view map\nset pm3d map interpolate 0,0\nset size ratio -1\n"
      "set xlabel 'x of C [m]'\nset ylabel 'y of C [m]'\nset cblabel '|F| [N]'\n"
      "set palette rgbformulae 33,13,10\nset title " +
      gnuplot_string(trial.label +
                     ": |F| at C for its best design (fav = " + format_value(trial.run.best_f, 6) +
                     " N, repetition " + std::to_string(trial.repetition) + ")") +
      "\nsplot datafile using 1:2:3 with pm3d notitle\n";
  return plotter.plot(name, data, script, 760, 600);
}

// The paper's view of Figures 8 and 9: |F| over the working area as a surface, for the best
// design found (over every solver) and for Table 2's, on one colour scale and one z range so
// that the two can be set side by side. Returns the HTML of both figures.
std::string force_surface_plots(Plotter& plotter, const RobotApr20Model& model, int case_number,
                                const campaign::Trial& best, const std::string& problem,
                                const std::string& stem) {
  const std::vector<double> table2 = robot_apr20_table2_design(case_number);
  double largest = 0.0;
  const std::string best_data = force_magnitude_data(model.force_field(best.run.best_x), largest);
  const std::string table2_data = force_magnitude_data(model.force_field(table2), largest);
  const double z_max = largest > 0.0 ? largest * 1.05 : 1.0;
  const std::string range = "[0:" + gnuplot_number(z_max) + "]";
  const auto surface = [&](const std::string& name, const std::string& data,
                           const std::string& title) {
    const RobotApr20Config& c = model.config();
    const std::string script =
        "set view 55, 325\nset pm3d depthorder border lc rgb '#404040' lw 0.4\n"
        "set colorbox vertical user origin 0.9, 0.3 size 0.025, 0.45\nset xrange [" +
        gnuplot_number(c.x_min_m) + ":" + gnuplot_number(c.x_max_m) + "]\nset yrange [" +
        gnuplot_number(c.y_min_m) + ":" + gnuplot_number(c.y_max_m) +
        "]\nset xyplane at 0\nset xlabel 'x of C [m]'\nset ylabel 'y of C [m]'\n"
        "set zlabel '|F| [N]' rotate parallel\nset cblabel '|F| [N]'\n"
        "set palette rgbformulae 33,13,10\nset zrange " +
        range + "\nset cbrange " + range + "\nset title " + gnuplot_string(title) +
        "\nsplot datafile using 1:2:3 with pm3d notitle\n";
    return plotter.plot(name, data, script, 760, 600);
  };
  const double table2_fav = model.average_force(table2);
  const double published = robot_apr20_table2_fav(case_number);
  const std::string best_title = problem + ", best design found (" + best.label + ", repetition " +
                                 std::to_string(best.repetition) +
                                 "): fav = " + format_value(best.run.best_f, 6) + " N";
  const std::string table2_title =
      problem + ", Table 2's design: fav = " + format_value(table2_fav, 6) + " N" +
      (std::isfinite(published) ? " (printed: " + format_real(published) + " N)" : "");
  std::string body =
      "<p>The paper's view: |F| as a surface over the working area, the best design found beside "
      "Table 2's, on one colour scale and z range (0 to " +
      html(format_value(z_max, 4)) + " N).</p>\n";
  body += image(surface("force-surface-" + stem + "-best", best_data, best_title), best_title);
  body +=
      image(surface("force-surface-" + stem + "-table2", table2_data, table2_title), table2_title);
  return body;
}

std::string landscape_plot(Plotter& plotter, const Problem& problem, const Layout& layout,
                           const ReportOptions& options, const std::string& name) {
  const int n = std::max(options.landscape_points_per_side, 5);
  std::vector<double> values;
  std::vector<std::array<double, 2>> points;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = problem.lower[0] + (problem.upper[0] - problem.lower[0]) * i / (n - 1);
      const double y = problem.lower[1] + (problem.upper[1] - problem.lower[1]) * j / (n - 1);
      const double point[2] = {x, y};
      double f = std::numeric_limits<double>::quiet_NaN();
      try {
        f = problem.objective(point);
      } catch (const std::exception&) {
      }
      values.push_back(std::isfinite(f) ? f : std::numeric_limits<double>::quiet_NaN());
      points.push_back({x, y});
    }
  std::vector<double> finite;
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return "";
  const double lo = *std::min_element(finite.begin(), finite.end());
  const double hi = *std::max_element(finite.begin(), finite.end());
  const double mid = campaign::median(finite);
  // A landscape whose range dwarfs its typical values (Rosenbrock's valley) is drawn in log scale.
  const bool log_scale = hi - lo > 100.0 * (mid - lo) && hi > lo;
  const double epsilon = 1e-6 * (hi - lo);
  std::ostringstream data;
  data << "# x y value\n";
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0 && k % static_cast<std::size_t>(n) == 0) data << '\n';
    const double v = log_scale ? std::log10(values[k] - lo + epsilon) : values[k];
    data << points[k][0] << ' ' << points[k][1] << ' ' << gnuplot_number(v) << '\n';
  }
  data << "\n\n";
  // Blocks 1..: sampled points of each solver (its best points when none were recorded), then
  // the best points of each solver.
  std::vector<std::string> labels;
  std::vector<bool> sampled;
  for (const auto& solver : layout.solvers) {
    const auto found = layout.trials.find({problem.id, solver});
    if (found == layout.trials.end()) continue;
    std::ostringstream block;
    std::size_t count = 0;
    bool any_sampled = false;
    for (const auto* trial : found->second)
      for (const auto& x : trial->run.sampled_points) {
        if (count++ >= options.max_points_per_solver || x.size() < 2) break;
        block << x[0] << ' ' << x[1] << '\n';
        any_sampled = true;
      }
    std::ostringstream best;
    for (const auto* trial : found->second)
      if (trial->run.best_x.size() >= 2)
        best << trial->run.best_x[0] << ' ' << trial->run.best_x[1] << '\n';
    labels.push_back(solver);
    sampled.push_back(any_sampled);
    const std::string best_text = best.str().empty() ? "NaN NaN\n" : best.str();
    data << "# sampled by " << printable_text(solver) << '\n'
         << (any_sampled ? block.str() : best_text) << "\n\n";
    data << "# best of " << printable_text(solver) << '\n' << best_text << "\n\n";
  }
  std::string script =
      "set view map\nset size ratio -1\nset key outside right top\n"
      "set xrange [" +
      gnuplot_number(problem.lower[0]) + ":" + gnuplot_number(problem.upper[0]) +
      "]\nset yrange [" + gnuplot_number(problem.lower[1]) + ":" +
      gnuplot_number(problem.upper[1]) + "]\n" + "set xlabel " +
      gnuplot_string(problem.variables.size() > 0 ? problem.variables[0].name : "x1") +
      "\nset ylabel " +
      gnuplot_string(problem.variables.size() > 1 ? problem.variables[1].name : "x2") +
      "\nset cblabel " + gnuplot_string(log_scale ? "log10(f - min + eps)" : "f") +
      "\nset palette rgbformulae 33,13,10\nset title " +
      gnuplot_string(problem.id + ": landscape and sampled points") +
      "\nset contour base\nset cntrparam levels auto 14\nunset surface\nset table " +
      gnuplot_string(name + "-contours.tmp") +
      "\nsplot datafile index 0 using 1:2:3 with lines\nunset table\nunset contour\n"
      "set surface\nplot datafile index 0 using 1:2:3 with image notitle, " +
      gnuplot_string(name + "-contours.tmp") + " with lines lc rgb '#404040' lw 0.6 notitle";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::string& color = layout.styles.at(labels[i]);
    script += ", datafile index " + std::to_string(1 + 2 * i) + " using 1:2 with points pt 7 ps " +
              (sampled[i] ? "0.35" : "1.0") + color + " title " +
              gnuplot_string(labels[i] + (sampled[i] ? " (sampled)" : " (best points)"));
    script += ", datafile index " + std::to_string(2 + 2 * i) +
              " using 1:2 with points pt 6 ps 1.6 lw 2" + color + " notitle";
  }
  return plotter.plot(name, data.str(), script + "\n", 820, 700);
}

std::string summary_table(const Layout& layout, const std::string& problem) {
  // Columns: the distinct targets of the problem's groups, in order of first appearance.
  std::vector<double> targets;
  std::set<double> seen;
  for (const auto& solver : layout.solvers) {
    const campaign::GroupAnalysis* group = layout.analysis.find(problem, solver);
    if (!group) continue;
    for (const auto& target : group->targets)
      if (std::isnan(target.target) || seen.insert(target.target).second)
        targets.push_back(target.target);
  }
  std::string out =
      "<table><tr><th>solver</th><th>trials</th><th>failures</th><th>best value: "
      "median [q1, q3]</th>";
  for (double t : targets)
    out += "<th>success f &le; " + html(format_value(t, 8)) + "</th><th>ERT " +
           html(format_value(t, 8)) + "</th>";
  out += "<th>median wall s</th></tr>\n";
  for (const auto& solver : layout.solvers) {
    const campaign::GroupAnalysis* group = layout.analysis.find(problem, solver);
    if (!group) continue;
    const campaign::Quartiles& best = group->best_f.quartiles;
    out += "<tr><td>" + html(solver) + "</td><td>" + std::to_string(group->trials.size()) +
           "</td><td>" + std::to_string(group->failures) + "</td><td>" +
           html(format_value(best.median, 7)) + " [" + html(format_value(best.q1, 5)) + ", " +
           html(format_value(best.q3, 5)) + "]</td>";
    for (double t : targets) {
      const campaign::TargetAnalysis* target = group->find_target(t);
      if (!target) {
        out += "<td>-</td><td>-</td>";
        continue;
      }
      out += "<td>" + std::to_string(target->successes) + "/" +
             std::to_string(group->trials.size()) + "</td><td>" +
             html(format_value(target->ert.value_or(kInfinity), 6)) + "</td>";
    }
    out += "<td>" + html(format_value(group->wall_seconds.quartiles.median, 4)) + "</td></tr>\n";
  }
  return out + "</table>\n";
}

std::string win_rate_matrix(const Layout& layout) {
  // (problem, repetition) -> solver -> best_f
  std::map<std::pair<std::string, std::uint64_t>, std::map<std::string, double>> outcomes;
  for (const auto& [key, trials] : layout.trials)
    for (const auto* trial : trials)
      outcomes[{key.first, trial->repetition}][key.second] = trial->run.best_f;
  std::string out = "<table class=\"matrix\"><tr><th>row beats column</th>";
  for (const auto& s : layout.solvers)
    out += "<th>" + html(s) + "</th>";
  out += "</tr>\n";
  for (const auto& a : layout.solvers) {
    out += "<tr><th>" + html(a) + "</th>";
    for (const auto& b : layout.solvers) {
      if (a == b) {
        out += "<td>-</td>";
        continue;
      }
      std::size_t wins = 0, games = 0;
      for (const auto& [key, by_solver] : outcomes) {
        const auto fa = by_solver.find(a), fb = by_solver.find(b);
        if (fa == by_solver.end() || fb == by_solver.end()) continue;
        ++games;
        wins += fa->second < fb->second ? 1 : 0;
      }
      const double share = games ? static_cast<double>(wins) / static_cast<double>(games) : 0.0;
      char cell[160];
      std::snprintf(
          cell, sizeof cell,
          "<td style=\"background:rgba(40,120,220,%.2f)\" title=\"%zu of %zu\">%.0f%%</td>",
          0.1 + 0.6 * share, wins, games, 100.0 * share);
      out += games ? std::string(cell) : std::string("<td>n/a</td>");
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 2em auto; max-width: 1200px; color: #222; }
h1 { font-size: 1.6em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th { background: #f3f3f3; } td:first-child, th:first-child { text-align: left; }
td.name { white-space: nowrap; } td.text { text-align: left; }
div.scroll { overflow-x: auto; max-width: 100%; }
figure { display: inline-block; margin: 0.5em; } img { max-width: 100%; }
figcaption { font-size: 0.85em; color: #555; } .note { color: #8a5a00; }
code { background: #f3f3f3; padding: 0 0.2em; }
)";

// Sets the title the browser test reads: every image loaded, no script error.
constexpr const char* kCheckScript = R"(
(function () {
  var errors = [];
  window.onerror = function (message) { errors.push(String(message)); };
  window.addEventListener('load', function () {
    var images = document.getElementsByTagName('img');
    var broken = [];
    for (var i = 0; i < images.length; ++i)
      if (!images[i].complete || images[i].naturalWidth === 0)
        broken.push(images[i].getAttribute('src'));
    if (errors.length === 0 && broken.length === 0) {
      document.title = 'report-ok';
    } else {
      document.title = 'report-broken: ' + broken.concat(errors).join(' ');
    }
  });
})();
)";

}  // namespace

std::optional<Problem> lookup_registered_problem(const std::string& id) {
  try {
    return make_problem(id);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

ReportOutput write_report(const campaign::ResultSet& results, const ReportOptions& options) {
  if (results.trials.empty())
    throw std::invalid_argument("the result set has no trials; nothing to report");
  ReportOutput output;
  if (const auto mixed = campaign::mixed_machines_warning(results))
    output.notes.push_back("the result set " + *mixed);
  std::filesystem::create_directories(options.out_dir);
  Plotter plotter(options, output);
  const Layout layout = layout_of(results);
  const std::uint64_t budget = results.campaign.budget;
  const auto lookup = options.problem_lookup ? options.problem_lookup : lookup_registered_problem;

  std::string body;
  const auto& spec = results.campaign;
  body += "<h1>gfobench report: " + html(spec.name.empty() ? "campaign" : spec.name) + "</h1>\n";
  body += "<p>" + std::to_string(results.trials.size()) +
          " trials: " + std::to_string(layout.problems.size()) + " problems, " +
          std::to_string(layout.solvers.size()) + " solvers, " +
          std::to_string(spec.repetitions.size()) + " repetitions, budget " +
          std::to_string(budget) + " evaluations per trial. Results: <code>" +
          html(options.source) + "</code>.</p>\n";
  body += "<table><tr><th>solver</th><th>id</th><th>options</th></tr>\n";
  for (const auto& s : spec.solvers) {
    std::string options_text;  // "name=value, name=value": wraps between options
    for (const auto& [name, value] : s.options)
      options_text += (options_text.empty() ? "" : ", ") + name + "=" + value;
    body += "<tr><td class=\"name\">" + html(s.label) + "</td><td class=\"name\">" + html(s.id) +
            "</td><td class=\"text\">" + html(options_text) + "</td></tr>\n";
  }
  body += "</table>\n<table><tr><th>machine</th><th></th></tr>\n";
  for (const auto& [key, value] : results.machine.items())
    body += "<tr><td>" + html(key) + "</td><td class=\"text\">" +
            html(value.is_string() ? value.get<std::string>() : value.dump()) + "</td></tr>\n";
  body += "</table>\n";

  // A BBOB campaign's problems are instances: COCO's view pools them per function, and
  // replaces their sections (hundreds of instances would give hundreds of plots).
  std::set<std::string> pooled;
  if (const auto bbob = campaign::analyze_bbob(results, layout.analysis)) {
    body += bbob_section(plotter, layout, *bbob, spec);
    for (const auto& group : layout.analysis.groups)
      if (campaign::bbob_problem_key(group.problem) &&
          group.targets.size() == bbob->precisions.size())
        pooled.insert(group.problem);
    output.notes.push_back(std::to_string(pooled.size()) +
                           " BBOB problems are shown in COCO's view only, without sections of "
                           "their own (summary.csv has every number)");
  }

  body += "<h2>All problems</h2>\n";
  const std::string aggregate = ecdf_plot(plotter, layout, layout.problems, budget, "ecdf-all",
                                          "runtime ECDF over all problems and targets");
  if (!aggregate.empty())
    body += image(aggregate,
                  "runtime ECDF over all problems: share of (trial, target) pairs "
                  "solved against evaluations");
  else
    output.notes.push_back("no targets in the campaign: no runtime ECDFs");
  body +=
      "<h3>Win rates</h3>\n<p>Share of (problem, repetition) pairs where the row solver's "
      "best value is strictly lower than the column solver's.</p>\n" +
      win_rate_matrix(layout);

  for (std::size_t p = 0; p < layout.problems.size(); ++p) {
    const std::string& problem = layout.problems[p];
    if (pooled.count(problem)) continue;
    const std::string stem = std::to_string(p) + "-" + slug(problem);
    body += "<h2 id=\"" + html(slug(problem)) + "\">" + html(problem) + "</h2>\n";
    body += summary_table(layout, problem);
    body += image(convergence_plot(plotter, layout, problem, budget, "convergence-" + stem),
                  problem + ": convergence (median and quartiles of the best value so far)");
    const std::string ecdf = ecdf_plot(plotter, layout, {problem}, budget, "ecdf-" + stem,
                                       problem + ": runtime ECDF over its targets");
    if (!ecdf.empty()) body += image(ecdf, problem + ": runtime ECDF");

    if (robot_apr20_case_of(problem)) {
      try {
        const RobotApr20Model model(robot_apr20_config_of(problem));
        body += "<h3>Force at C over the working area (cf. the paper's Figures 8 and 9)</h3>\n";
        for (std::size_t s = 0; s < layout.solvers.size(); ++s) {
          const auto found = layout.trials.find({problem, layout.solvers[s]});
          if (found == layout.trials.end()) continue;
          const campaign::Trial* best = best_trial(found->second);
          if (!best || best->run.best_x.size() != model.dimension()) continue;
          body += image(
              force_field_plot(plotter, model, *best, "force-" + stem + "-" + std::to_string(s)),
              problem + ", " + layout.solvers[s] + ": |F| for its best design");
        }
        Trials all;  // of every solver: the best design found for the surfaces
        for (const auto& solver : layout.solvers) {
          const auto found = layout.trials.find({problem, solver});
          if (found != layout.trials.end())
            all.insert(all.end(), found->second.begin(), found->second.end());
        }
        const campaign::Trial* best = best_trial(all);
        const bool surface = model.config().grid_x >= 2 && model.config().grid_y >= 2;
        if (best && best->run.best_x.size() == model.dimension() && surface)
          body += force_surface_plots(plotter, model, *robot_apr20_case_of(problem), *best, problem,
                                      stem);
      } catch (const std::invalid_argument& error) {
        output.notes.push_back(problem + ": no force field (" + error.what() + ")");
      }
    }

    const std::optional<Problem> built = lookup(problem);
    if (!built) {
      output.notes.push_back(problem + ": not a problem this gfobench can build; no landscape");
    } else if (built->dimension() == 2) {
      Problem named = *built;
      named.id = problem;
      const std::string landscape =
          landscape_plot(plotter, named, layout, options, "landscape-" + stem);
      if (!landscape.empty())
        body += image(landscape, problem +
                                     ": landscape with the points each solver sampled "
                                     "(large rings: best points)");
      else
        output.notes.push_back(problem + ": no finite value on the landscape grid");
    }
  }

  std::string notes;
  for (const auto& note : output.notes)
    notes += "<li>" + html(note) + "</li>\n";
  if (!notes.empty()) body += "<h2>Notes</h2>\n<ul class=\"note\">" + notes + "</ul>\n";

  // Every table in a box of its own that scrolls sideways when the table is wider than the page.
  std::string boxed;
  for (std::size_t at = 0;;) {
    const std::size_t open = body.find("<table", at);
    if (open == std::string::npos) {
      boxed += body.substr(at);
      break;
    }
    const std::size_t close = body.find("</table>", open);
    const std::size_t end = close == std::string::npos ? body.size() : close + 8;
    boxed += body.substr(at, open - at) + "<div class=\"scroll\">" + body.substr(open, end - open) +
             "</div>";
    at = end;
  }
  body = std::move(boxed);

  const std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>gfobench report</title>\n<style>" +
      std::string(kStyle) + "</style>\n<script>" + kCheckScript + "</script>\n</head>\n<body>\n" +
      body + "</body>\n</html>\n";
  output.index = options.out_dir / "index.html";
  write_file_atomically(output.index, page);
  return output;
}

}  // namespace gfo::report
