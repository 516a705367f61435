// gfobench._gfobench: the compiled part of the gfobench Python package (gfobench/__init__.py
// adds the Python-side conveniences). Problems, gfo::solve, campaigns, the command line, and
// Python optimisers as solvers (python_solver.hpp), result sets and their analysis
// (results_binding.hpp).
//
// Contract:
// - Problem: a gfo::Problem. Calling it checks the point's shape and box (ValueError naming the
//   coordinate) and returns the raw objective; evaluate_batch uses the problem's batch path.
//   Both run holding the GIL (a Problem is not shared between threads).
// - solve and run_campaign release the GIL while C++ runs; Python solvers take it back for
//   their calls. run_campaign polls for Ctrl-C every 100 ms: it then lets the running trials
//   finish (they are journaled) and raises KeyboardInterrupt; the same call resumes.
// - A C++ std::invalid_argument becomes ValueError, std::runtime_error RuntimeError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include <gfo/campaign/campaign_file.hpp>
#include <gfo/campaign/results.hpp>
#include <gfo/campaign/runner.hpp>
#include <gfo/cli/command_line.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/solvers/registry.hpp>
#include <gfo/solvers/result_json.hpp>
#include "conversions.hpp"
#include "python_solver.hpp"
#include "results_binding.hpp"

namespace gfo::python {

namespace {

using ProblemPointer = std::shared_ptr<Problem>;

double evaluate(const Problem& problem, const PointArray& x) {
  const auto point = point_view(problem, x);
  check_point(problem, point);
  return problem.objective(point);
}

py::array_t<double> evaluate_batch(const Problem& problem, const PointArray& xs) {
  std::size_t n = 0;
  const auto points = batch_view(problem, xs, n);
  const std::size_t d = problem.dimension();
  for (std::size_t i = 0; i < n; ++i)
    check_point(problem, points.subspan(i * d, d));
  py::array_t<double> values(static_cast<py::ssize_t>(n));
  const std::span<double> out(values.mutable_data(), n);
  if (problem.objective_batch) {
    if (n != 0) problem.objective_batch(points, out);
  } else {
    for (std::size_t i = 0; i < n; ++i)
      out[i] = problem.objective(points.subspan(i * d, d));
  }
  return values;
}

py::array_t<double> constraints(const Problem& problem, const PointArray& x) {
  const auto point = point_view(problem, x);
  check_point(problem, point);
  std::vector<double> g(problem.num_constraints);
  if (problem.is_constrained()) problem.constraints(point, g);
  return to_numpy(g);
}

py::object best_known(const Problem& problem) {
  if (!problem.best_known) return py::none();
  const BestKnown& best = *problem.best_known;
  return py::make_tuple(best.value,
                        best.x.empty() ? py::object(py::none()) : py::object(to_numpy(best.x)));
}

std::string problem_repr(const Problem& problem) {
  return "<gfobench.Problem '" + problem.id + "', dimension " +
         std::to_string(problem.dimension()) + ">";
}

py::object solve_binding(const py::object& problem_or_id, const std::string& solver_id,
                         std::uint64_t budget, std::uint64_t seed, const py::object& options,
                         std::optional<double> target, std::optional<double> max_wall_seconds,
                         std::size_t record_points) {
  ProblemPointer problem;
  if (py::isinstance<py::str>(problem_or_id))
    problem = std::make_shared<Problem>(make_problem(problem_or_id.cast<std::string>()));
  else if (py::isinstance<Problem>(problem_or_id))
    problem = problem_or_id.cast<ProblemPointer>();
  else
    throw std::invalid_argument("solve: problem is " + py::repr(problem_or_id).cast<std::string>() +
                                "; expected a problem id (str) or a gfobench.Problem");
  const std::unique_ptr<Solver> solver = make_solver(solver_id, option_map(options));
  RunOptions run;
  run.budget = budget;
  run.seed = seed;
  run.target = target;
  run.max_wall_seconds = max_wall_seconds;
  run.record_points = record_points;
  RunResult result;
  {
    py::gil_scoped_release release;
    result = solve(*problem, *solver, run);
  }
  auto dict = to_python(to_json(result)).cast<py::dict>();
  dict["options"] = solver->options();
  return dict;
}

py::dict run_campaign_binding(const std::string& campaign, bool is_text,
                              const std::optional<std::string>& out, unsigned jobs) {
  const campaign::CampaignSpec spec = is_text ? campaign::parse_campaign(campaign, "<text>")
                                              : campaign::read_campaign_file(campaign);
  campaign::RunnerOptions options;
  options.out_dir = out ? std::filesystem::path(*out) : std::filesystem::path("out") / spec.name;
  options.jobs = jobs;
  std::atomic<bool> stop{false};
  options.stop = &stop;

  campaign::CampaignRun outcome;
  std::exception_ptr failure;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::thread runner([&] {
      try {
        outcome = campaign::run_campaign(spec, options);
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) {
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
          PyErr_Clear();
          interrupted = true;
          stop = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    runner.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (interrupted && !outcome.complete) {
    const std::string message = "campaign '" + spec.name +
                                "' interrupted: " + std::to_string(outcome.results.trials.size()) +
                                " of " + std::to_string(outcome.total) + " trials are kept in " +
                                outcome.journal.string() + "; the same call resumes it";
    PyErr_SetString(PyExc_KeyboardInterrupt, message.c_str());
    throw py::error_already_set();
  }
  py::dict result;
  result["name"] = spec.name;
  result["out"] = options.out_dir.string();
  result["journal"] = outcome.journal.string();
  result["results_file"] = outcome.complete
                               ? py::object(py::str((options.out_dir / "results.json").string()))
                               : py::object(py::none());
  result["complete"] = outcome.complete;
  result["total"] = outcome.total;
  result["ran"] = outcome.ran;
  result["resumed"] = outcome.resumed;
  return result;
}

int command_line(const std::vector<std::string>& arguments) {
  std::vector<std::string> storage = {"gfobench"};
  storage.insert(storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& argument : storage)
    argv.push_back(argument.data());
  argv.push_back(nullptr);
  py::gil_scoped_release release;
  return cli::run_command_line(static_cast<int>(storage.size()), argv.data());
}

py::list option_docs(const std::vector<OptionDoc>& docs) {
  py::list list;
  for (const auto& doc : docs) {
    py::dict item;
    item["name"] = doc.name;
    item["default"] = doc.default_value;
    item["description"] =
        doc.rule.empty() ? doc.description : doc.description + " (" + doc.rule + ")";
    list.append(item);
  }
  return list;
}

py::list parameter_docs(const std::vector<ParameterDoc>& docs) {
  py::list list;
  for (const auto& doc : docs) {
    py::dict item;
    item["name"] = doc.name;
    item["default"] = doc.default_value;
    item["description"] = doc.description;
    list.append(item);
  }
  return list;
}

}  // namespace

void bind_module(py::module_& module) {
  module.doc() = "The compiled part of gfobench; use the gfobench package.";

  py::class_<Problem, std::shared_ptr<Problem>>(module, "Problem",
                                                "A gfobench problem: minimise over a box.")
      .def("__call__", &evaluate, py::arg("x"),
           "The objective at x (shape (dimension,)); ValueError outside the box.")
      .def("evaluate_batch", &evaluate_batch, py::arg("xs"),
           "The objective at each row of xs (shape (n, dimension)), through the problem's batch "
           "path when it has one.")
      .def("constraints", &constraints, py::arg("x"),
           "The constraint values g(x) (feasible when every g_i <= 0); empty when unconstrained.")
      .def_property_readonly("id", [](const Problem& p) { return p.id; })
      .def_property_readonly("description", [](const Problem& p) { return p.description; })
      .def_property_readonly("source", [](const Problem& p) { return p.source; })
      .def_property_readonly("dimension", &Problem::dimension)
      .def_property_readonly("lower", [](const Problem& p) { return to_numpy(p.lower); })
      .def_property_readonly("upper", [](const Problem& p) { return to_numpy(p.upper); })
      .def_property_readonly("best_known", &best_known,
                             "(value, x) of the best point known, x None when not known; None "
                             "when nothing is known.")
      .def_property_readonly("lower_bound", [](const Problem& p) { return p.lower_bound; })
      .def_property_readonly("num_constraints", [](const Problem& p) { return p.num_constraints; })
      .def_property_readonly("variables",
                             [](const Problem& p) {
                               py::list list;
                               for (const auto& variable : p.variables)
                                 list.append(py::make_tuple(variable.name, variable.unit));
                               return list;
                             })
      .def("__repr__", &problem_repr);

  module.def(
      "problem", [](const std::string& id) { return std::make_shared<Problem>(make_problem(id)); },
      py::arg("id"), "The problem named by id, e.g. 'branin' or 'robot-apr20-case1:grid=37'.");
  module.def("problems", &listed_problem_ids, "The ids of the listed problems.");
  module.def(
      "solvers",
      [] {
        std::vector<std::string> ids;
        for (const auto& info : solver_infos())
          ids.push_back(info.id);
        return ids;
      },
      "The ids of the registered solvers, Python ones included.");
  module.def(
      "solver_info",
      [](const std::string& id) {
        const std::vector<OptionDoc> docs = solver_option_docs(id);  // checks the id
        py::dict info;
        for (const auto& solver : solver_infos())
          if (solver.id == id) {
            info["id"] = solver.id;
            info["family"] = solver.family;
            info["summary"] = solver.summary;
          }
        info["options"] = option_docs(docs);
        return info;
      },
      py::arg("id"), "The family, summary and options (with defaults) of solver id.");
  module.def(
      "problem_parameters",
      [](const std::string& id) { return parameter_docs(problem_parameter_docs(id)); },
      py::arg("id"), "The parameters problem id accepts after ':', with defaults.");

  module.def("_solve", &solve_binding, py::arg("problem"), py::arg("solver"), py::arg("budget"),
             py::arg("seed"), py::arg("options"), py::arg("target"), py::arg("max_wall_seconds"),
             py::arg("record_points"));
  module.def("_run_campaign", &run_campaign_binding, py::arg("campaign"), py::arg("is_text"),
             py::arg("out"), py::arg("jobs"));
  module.def(
      "_load_results",
      [](const std::string& path) {
        return to_python(campaign::to_json(campaign::load_results(path)));
      },
      py::arg("path"));
  module.def("_main", &command_line, py::arg("arguments"));

  bind_python_solvers(module);
  bind_results(module);
}

}  // namespace gfo::python

PYBIND11_MODULE(_gfobench, module) {
  gfo::python::bind_module(module);
}
