#include "results_binding.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <gfo/campaign/analysis.hpp>
#include <gfo/campaign/results.hpp>
#include <gfo/common/format.hpp>
#include "conversions.hpp"

namespace gfo::python {

namespace {

// The set and its analysis, which points into it: made in place, never copied or moved.
struct LoadedResults {
  explicit LoadedResults(const std::string& file_or_dir)
      : path(file_or_dir),
        set(campaign::load_results(file_or_dir)),
        analysis(campaign::analyze(set)),
        bbob(campaign::analyze_bbob(set, analysis)) {}
  LoadedResults(const LoadedResults&) = delete;
  LoadedResults& operator=(const LoadedResults&) = delete;

  std::string path;
  campaign::ResultSet set;
  campaign::Analysis analysis;
  std::optional<campaign::BbobAnalysis> bbob;
};

py::object optional_number(const std::optional<double>& value) {
  return value ? py::object(py::float_(*value)) : py::object(py::none());
}

void put_sample(py::dict& row, const std::string& name, const campaign::Sample& sample) {
  row[py::str(name + "_q1")] = sample.quartiles.q1;
  row[py::str(name + "_median")] = sample.quartiles.median;
  row[py::str(name + "_q3")] = sample.quartiles.q3;
}

template <typename T>
std::string list_text(const std::vector<T>& items) {
  std::string text;
  for (const auto& item : items) {
    if (!text.empty()) text += ", ";
    if constexpr (std::is_same_v<T, std::string>)
      text += "'" + item + "'";
    else if constexpr (std::is_floating_point_v<T>)
      text += format_real(item);
    else
      text += std::to_string(item);
  }
  return text;
}

py::list group_rows(const LoadedResults& results) {
  py::list rows;
  for (const campaign::GroupAnalysis& group : results.analysis.groups) {
    py::dict row;
    row["problem"] = group.problem;
    row["solver"] = group.solver_label;
    row["solver_id"] = group.solver_id;
    row["trials"] = group.trials.size();
    row["failures"] = group.failures;
    put_sample(row, "best_f", group.best_f);
    put_sample(row, "wall_seconds", group.wall_seconds);
    put_sample(row, "cpu_seconds", group.cpu_seconds);
    put_sample(row, "objective_seconds", group.objective_seconds);
    put_sample(row, "solver_seconds", group.solver_seconds);
    row["objective_share"] = group.objective_share;
    py::list targets;
    for (const campaign::TargetAnalysis& target : group.targets) {
      py::dict cell;
      cell["target"] = target.target;
      cell["successes"] = target.successes;
      cell["success_rate"] = target.success_rate;
      cell["ert"] = optional_number(target.ert);
      put_sample(cell, "evaluations", target.evaluations);
      targets.append(cell);
    }
    row["targets"] = targets;
    rows.append(row);
  }
  return rows;
}

const campaign::BbobAnalysis& coco_view(const LoadedResults& results) {
  if (!results.bbob)
    throw std::invalid_argument(
        "the result set " + results.path +
        " has no COCO view: it needs relative targets (targets = \"bbob\" or relative_targets in "
        "the campaign) and trials on BBOB problems (ids bbob-fF-D or a [suite])");
  return *results.bbob;
}

void check_solver(const campaign::BbobAnalysis& bbob, const std::string& solver) {
  for (const auto& known : bbob.solvers)
    if (known == solver) return;
  throw std::invalid_argument("solver '" + solver +
                              "' has no trial on a BBOB problem in this result set; it has " +
                              list_text(bbob.solvers));
}

void check_dimension(const campaign::BbobAnalysis& bbob, std::size_t dimension) {
  for (const auto known : bbob.dimensions)
    if (known == dimension) return;
  throw std::invalid_argument("dimension " + std::to_string(dimension) +
                              " has no BBOB trial in this result set; it has " +
                              list_text(bbob.dimensions));
}

void check_function(const campaign::BbobAnalysis& bbob, int function) {
  for (const auto known : bbob.functions)
    if (known == function) return;
  throw std::invalid_argument("BBOB function f" + std::to_string(function) +
                              " has no trial in this result set; it has " +
                              list_text(bbob.functions));
}

// The index of `precision` among the campaign's, matched to 1e-9 relative: 1e-8 typed in Python
// names COCO's 10^-8 whatever its last bit.
std::size_t precision_index(const campaign::BbobAnalysis& bbob, double precision) {
  for (std::size_t i = 0; i < bbob.precisions.size(); ++i)
    if (std::abs(bbob.precisions[i] - precision) <= 1e-9 * std::abs(bbob.precisions[i])) return i;
  throw std::invalid_argument("precision " + format_real(precision) +
                              " is not one of the result set's target precisions (" +
                              list_text(bbob.precisions) + ")");
}

py::dict coco_rows(const LoadedResults& results) {
  const campaign::BbobAnalysis& bbob = coco_view(results);
  py::list samples;
  for (const auto& [key, runtimes] : bbob.samples) {
    const auto& [solver, function, dimension] = key;
    for (std::size_t t = 0; t < runtimes.size() && t < bbob.precisions.size(); ++t) {
      py::dict row;
      row["solver"] = solver;
      row["function"] = function;
      row["dimension"] = dimension;
      row["precision"] = bbob.precisions[t];
      row["trials"] = runtimes[t].evaluations.size();
      row["successes"] = runtimes[t].successes;
      row["ert"] = optional_number(runtimes[t].ert);
      samples.append(row);
    }
  }
  py::dict view;
  view["precisions"] = bbob.precisions;
  view["solvers"] = bbob.solvers;
  view["functions"] = bbob.functions;
  view["dimensions"] = bbob.dimensions;
  view["samples"] = samples;
  return view;
}

std::vector<double> simulated_runtimes(const LoadedResults& results, const std::string& solver,
                                       int function, std::size_t dimension, double precision) {
  const campaign::BbobAnalysis& bbob = coco_view(results);
  check_solver(bbob, solver);
  check_function(bbob, function);
  check_dimension(bbob, dimension);
  const std::size_t index = precision_index(bbob, precision);
  py::gil_scoped_release release;
  return bbob.simulated_runtimes(solver, function, dimension, index);
}

std::vector<double> runtime_ecdf(const LoadedResults& results, const std::string& solver,
                                 std::size_t dimension,
                                 const std::optional<std::vector<int>>& functions,
                                 const std::vector<double>& evaluations_per_dimension) {
  const campaign::BbobAnalysis& bbob = coco_view(results);
  check_solver(bbob, solver);
  check_dimension(bbob, dimension);
  if (functions)
    for (const int function : *functions)
      check_function(bbob, function);
  for (const double x : evaluations_per_dimension)
    if (!(x >= 0.0))
      throw std::invalid_argument("evaluations per dimension " + format_real(x) +
                                  " given; expected numbers >= 0");
  py::gil_scoped_release release;
  return bbob.runtime_ecdf(solver, dimension, functions ? *functions : bbob.functions,
                           evaluations_per_dimension);
}

}  // namespace

void bind_results(py::module_& module) {
  py::class_<LoadedResults, std::shared_ptr<LoadedResults>>(
      module, "_ResultSet", "A result set and its analysis (use gfobench.load_results).")
      .def(py::init([](const std::string& path) {
             py::gil_scoped_release release;
             return std::make_shared<LoadedResults>(path);
           }),
           py::arg("path"))
      .def_readonly("path", &LoadedResults::path)
      .def(
          "to_dict", [](const LoadedResults& r) { return to_python(campaign::to_json(r.set)); },
          "results.json's content as plain Python values.")
      .def("groups", &group_rows,
           "Per (problem, solver label) of the analysis: counts, quartiles, objective share and "
           "per target successes, success rate and ERT.")
      .def("coco", &coco_rows,
           "COCO's view (instances pooled per function and dimension): precisions, solvers, "
           "functions, dimensions and per (solver, function, dimension, precision) trials, "
           "successes and ERT; ValueError when the set has none.")
      .def("simulated_runtimes", &simulated_runtimes, py::arg("solver"), py::arg("function"),
           py::arg("dimension"), py::arg("precision"),
           "COCO's simulated runtimes (with restarts) to f_opt + precision, ascending.")
      .def("runtime_ecdf", &runtime_ecdf, py::arg("solver"), py::arg("dimension"),
           py::arg("functions"), py::arg("evaluations_per_dimension"),
           "COCO's runtime ECDF at each number of evaluations per variable.");
}

}  // namespace gfo::python
