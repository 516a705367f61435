// The APR 20 robot's views: per solver the force |F| at C over the working area for its best
// design as a map, then in the paper's view of its Figures 8 and 9, as pm3d surfaces, the best
// design found beside Table 2's on one colour scale and z range; and the paper's published fav
// as the reference line of the convergence plot.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <gfo/common/format.hpp>
#include <gfo/problems/robot_apr20.hpp>
#include <gfo/report/value_format.hpp>

#include "report/sections/sections.hpp"

namespace gfo::report::detail {
namespace {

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

std::string force_field_plot(ReportContext& context, const RobotApr20Model& model,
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
  return context.plot(name, data, script, 760, 600);
}

// The paper's view of Figures 8 and 9: |F| over the working area as a surface, for the best
// design found (over every solver) and for Table 2's, on one colour scale and one z range so
// that the two can be set side by side. Returns the HTML of both figures.
std::string force_surface_plots(ReportContext& context, const RobotApr20Model& model,
                                int case_number, const campaign::Trial& best,
                                const std::string& problem, const std::string& stem) {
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
    return context.plot(name, data, script, 760, 600);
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
  body +=
      figure_html(surface("force-surface-" + stem + "-best", best_data, best_title), best_title);
  body += figure_html(surface("force-surface-" + stem + "-table2", table2_data, table2_title),
                      table2_title);
  return body;
}

void write_force_views(ReportContext& context, const ReportProblem& problem, HtmlWriter& page) {
  const auto robot_case = robot_apr20_case_of(problem.id);
  if (!robot_case) return;
  const std::string& stem = problem.stem;
  try {
    const RobotApr20Model model(robot_apr20_config_of(problem.id));
    std::string body =
        "<h3>Force at C over the working area (cf. the paper's Figures 8 and 9)</h3>\n";
    const auto& solvers = context.solvers();
    for (std::size_t s = 0; s < solvers.size(); ++s) {
      const Trials* found = context.trials(problem.id, solvers[s]);
      if (!found) continue;
      const campaign::Trial* best = best_trial(*found);
      if (!best || best->run.best_x.size() != model.dimension()) continue;
      body += figure_html(
          force_field_plot(context, model, *best, "force-" + stem + "-" + std::to_string(s)),
          problem.id + ", " + solvers[s] + ": |F| for its best design");
    }
    Trials all;  // of every solver: the best design found for the surfaces
    for (const auto& solver : solvers) {
      const Trials* found = context.trials(problem.id, solver);
      if (found) all.insert(all.end(), found->begin(), found->end());
    }
    const campaign::Trial* best = best_trial(all);
    const bool surface = model.config().grid_x >= 2 && model.config().grid_y >= 2;
    if (best && best->run.best_x.size() == model.dimension() && surface)
      body += force_surface_plots(context, model, *robot_case, *best, problem.id, stem);
    page.html(body);
  } catch (const std::invalid_argument& error) {
    context.note(problem.id + ": no force field (" + error.what() + ")");
  }
}

}  // namespace

ProblemSection robot_apr20_section() {
  ProblemSection section{"robot-apr20", write_force_views};
  section.reference = [](const std::string& problem) -> std::optional<ReferenceLine> {
    const auto robot_case = robot_apr20_case_of(problem);
    if (!robot_case) return std::nullopt;
    const double published = robot_apr20_table2_fav(*robot_case);
    return ReferenceLine{published, "paper, Table 2: fav = " + format_real(published) + " N"};
  };
  return section;
}

}  // namespace gfo::report::detail
