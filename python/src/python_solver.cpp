#include "python_solver.hpp"

#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <gfo/solvers/registry.hpp>
#include "conversions.hpp"

namespace gfo::python {

namespace {

// The Python exceptions of the stop rules, one C++ type each so that pybind11 translates them.
struct StopError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct BudgetExhaustedError : StopError {
  using StopError::StopError;
};
struct TargetReachedError : StopError {
  using StopError::StopError;
};
struct TimeLimitError : StopError {
  using StopError::StopError;
};

py::exception<StopError>* stop_type = nullptr;
py::exception<BudgetExhaustedError>* budget_type = nullptr;
py::exception<TargetReachedError>* target_type = nullptr;
py::exception<TimeLimitError>* time_type = nullptr;

using OptionValue = std::variant<long long, double, bool, std::string>;

struct OptionSpec {
  std::string name;
  OptionValue default_value;
  std::vector<std::string> allowed;  // for a str option
  std::string description;
};

// The options each Python solver declared. Only C++ values here: the functions themselves
// live in the module's dict _python_solvers, so that nothing Python is released without the GIL.
std::mutex registry_mutex;
std::map<std::string, std::vector<OptionSpec>, std::less<>> declared_options;

constexpr const char* kModuleName = "gfobench._gfobench";

// The evaluator of a running trial, shared by the Python handles of it.
struct TrialState {
  Evaluator* evaluator = nullptr;  // null once the trial's function has returned
  std::optional<StopReason> stop;

  Evaluator& require() const {
    if (evaluator == nullptr)
      throw std::runtime_error(
          "this problem's trial has ended; a problem handed to a Python solver may be used only "
          "during that solver's call");
    return *evaluator;
  }
};

[[noreturn]] void raise_stop(TrialState& state, StopReason reason) {
  state.stop = reason;
  const Evaluator& evaluator = *state.evaluator;
  switch (reason) {
    case StopReason::budget_exhausted:
      throw BudgetExhaustedError("the budget of " + std::to_string(evaluator.budget()) +
                                 " evaluations is spent");
    case StopReason::target_reached:
      throw TargetReachedError("the target " + format_real(*evaluator.rules().target) +
                               " is reached after " + std::to_string(evaluator.evaluations()) +
                               " evaluations");
    case StopReason::time_limit:
      throw TimeLimitError("the time limit of " + format_real(*evaluator.rules().max_wall_seconds) +
                           " s has passed");
  }
  throw StopError("stop requested");
}

// What a Python solver sees of its trial: the problem, and evaluations through the Evaluator.
class TrialProblem {
 public:
  explicit TrialProblem(std::shared_ptr<TrialState> state) : state_(std::move(state)) {}

  const Evaluator& evaluator() const { return state_->require(); }

  double call(const PointArray& x) {
    Evaluator& evaluator = state_->require();
    if (state_->stop) raise_stop(*state_, *state_->stop);
    const auto point = point_view(evaluator.problem_id(), evaluator.dimension(), x);
    try {
      return evaluator(point);
    } catch (const StopRequested& stop) {
      raise_stop(*state_, stop.reason);
    }
  }

  py::array_t<double> evaluate_batch(const PointArray& xs) {
    Evaluator& evaluator = state_->require();
    if (state_->stop) raise_stop(*state_, *state_->stop);
    std::size_t n = 0;
    const auto points = batch_view(evaluator.problem_id(), evaluator.dimension(), xs, n);
    py::array_t<double> values(static_cast<py::ssize_t>(n));
    try {
      evaluator.evaluate_batch(points, {values.mutable_data(), n});
    } catch (const StopRequested& stop) {
      raise_stop(*state_, stop.reason);
    }
    return values;
  }

 private:
  std::shared_ptr<TrialState> state_;
};

std::string python_error_text(const py::error_already_set& error) {
  std::string text = py::str(error.type().attr("__name__")).cast<std::string>();
  const std::string value = py::str(error.value()).cast<std::string>();
  if (!value.empty()) text += ": " + value;
  // The innermost frame: where the optimiser failed. An error raised by the call itself (a
  // function that takes other arguments, a class, a builtin such as len) has no traceback: the
  // handle is then null, not None.
  py::object frame = error.trace();
  if (frame && !frame.is_none()) {
    while (!frame.attr("tb_next").is_none())
      frame = frame.attr("tb_next");
    text += " (at " +
            py::str(frame.attr("tb_frame").attr("f_code").attr("co_filename")).cast<std::string>() +
            ":" + py::str(frame.attr("tb_lineno")).cast<std::string>() + ")";
  }
  return text;
}

class PythonSolver final : public Solver {
 public:
  PythonSolver(std::string id, ParameterMap resolved,
               std::vector<std::pair<std::string, OptionValue>> values)
      : Solver(std::move(id), std::move(resolved)), values_(std::move(values)) {}

  std::string minimize(Evaluator& evaluator, std::uint64_t seed) const override {
    py::gil_scoped_acquire gil;
    auto state = std::make_shared<TrialState>();
    state->evaluator = &evaluator;
    struct Detach {
      TrialState& state;
      ~Detach() { state.evaluator = nullptr; }
    } detach{*state};

    const py::dict solvers = py::module_::import(kModuleName).attr("_python_solvers");
    if (!solvers.contains(id()))
      throw std::runtime_error("the Python function of solver '" + id() + "' is not registered");
    const py::object function = solvers[py::str(id())];
    py::dict keywords;
    for (const auto& [name, value] : values_)
      keywords[py::str(name)] = std::visit([](const auto& v) { return py::cast(v); }, value);

    py::object returned;
    try {
      returned = function(py::cast(TrialProblem(state)), seed, **keywords);
    } catch (const py::error_already_set& error) {
      if (state->stop) throw StopRequested{*state->stop};
      throw std::runtime_error(python_error_text(error));
    }
    if (state->stop) throw StopRequested{*state->stop};
    if (returned.is_none()) return "the Python function returned";
    if (py::isinstance<py::str>(returned)) return returned.cast<std::string>();
    throw std::runtime_error("the Python function of solver '" + id() + "' returned " +
                             py::repr(returned).cast<std::string>() +
                             "; expected None or a str (the run's message)");
  }

 private:
  std::vector<std::pair<std::string, OptionValue>> values_;
};

std::unique_ptr<Solver> make_python_solver(const std::string& id, ParameterReader& reader) {
  std::vector<OptionSpec> specs;
  {
    std::lock_guard lock(registry_mutex);
    specs = declared_options.at(id);
  }
  std::vector<std::pair<std::string, OptionValue>> values;
  for (const auto& spec : specs) {
    OptionValue value;
    if (const auto* integer = std::get_if<long long>(&spec.default_value))
      value = reader.integer(spec.name, *integer, spec.description);
    else if (const auto* real = std::get_if<double>(&spec.default_value))
      value = reader.real(spec.name, *real, spec.description);
    else if (const auto* boolean = std::get_if<bool>(&spec.default_value))
      value = reader.boolean(spec.name, *boolean, spec.description);
    else
      value = reader.choice(spec.name, std::get<std::string>(spec.default_value), spec.allowed,
                            spec.description);
    values.emplace_back(spec.name, std::move(value));
  }
  return std::make_unique<PythonSolver>(id, reader.resolved(), std::move(values));
}

// An option declaration: default, (default, description) or (default, description, allowed).
OptionSpec option_spec(const std::string& solver, const std::string& name, py::handle given) {
  OptionSpec spec{name, 0LL, {}, ""};
  py::handle default_value = given;
  py::object allowed = py::none();
  if (py::isinstance<py::tuple>(given)) {
    const auto items = given.cast<py::tuple>();
    if (items.size() < 2 || items.size() > 3 || !py::isinstance<py::str>(items[1]))
      throw std::invalid_argument("register_solver('" + solver + "'): option '" + name + "' is " +
                                  py::repr(given).cast<std::string>() +
                                  "; expected a default, (default, description) or (default, "
                                  "description, allowed values)");
    default_value = items[0];
    spec.description = items[1].cast<std::string>();
    if (items.size() == 3) allowed = items[2];
  }
  auto refuse = [&](const std::string& expected) {
    throw std::invalid_argument("register_solver('" + solver + "'): option '" + name +
                                "' has default " + py::repr(default_value).cast<std::string>() +
                                "; expected " + expected);
  };
  if (py::isinstance<py::bool_>(default_value)) {
    spec.default_value = default_value.cast<bool>();
  } else if (py::isinstance<py::int_>(default_value)) {
    spec.default_value = default_value.cast<long long>();
  } else if (py::isinstance<py::float_>(default_value)) {
    spec.default_value = default_value.cast<double>();
  } else if (py::isinstance<py::str>(default_value)) {
    spec.default_value = default_value.cast<std::string>();
    if (allowed.is_none())
      refuse("a str option to list its allowed values: (default, description, [values])");
    for (const auto& value : allowed)
      spec.allowed.push_back(py::str(value).cast<std::string>());
    bool found = false;
    for (const auto& value : spec.allowed)
      found = found || value == std::get<std::string>(spec.default_value);
    if (!found) refuse("one of its allowed values");
  } else {
    refuse("an int, float, bool or str");
  }
  if (!allowed.is_none() && !std::holds_alternative<std::string>(spec.default_value))
    refuse("allowed values only for a str option");
  return spec;
}

void register_python_solver(const std::string& id, const py::object& function,
                            const std::string& summary, const std::string& family,
                            const py::object& options, bool replace) {
  if (!PyCallable_Check(function.ptr()))
    throw std::invalid_argument("register_solver('" + id + "'): the function is " +
                                py::repr(function).cast<std::string>() +
                                "; expected a callable function(problem, seed, **options)");
  std::vector<OptionSpec> specs;
  if (!options.is_none()) {
    if (!py::isinstance<py::dict>(options))
      throw std::invalid_argument("register_solver('" + id + "'): options is " +
                                  py::repr(options).cast<std::string>() +
                                  "; expected a dict {name: default}");
    for (const auto& [key, value] : options.cast<py::dict>())
      specs.push_back(option_spec(id, py::str(key).cast<std::string>(), value));
  }
  py::dict solvers = py::module_::import(kModuleName).attr("_python_solvers");
  std::lock_guard lock(registry_mutex);
  if (declared_options.contains(id)) {
    if (!replace)
      throw std::invalid_argument("register_solver: a Python solver '" + id +
                                  "' is already registered; pass replace=True to replace it");
    // The C++ entry stays: its factory reads the declarations by id.
  } else {
    const auto make = [id](const ParameterMap& given) {
      ParameterReader reader(given, "solver '" + id + "'");
      auto solver = make_python_solver(id, reader);
      reader.finish();
      return solver;
    };
    const auto docs = [id] {
      ParameterReader reader({}, "solver '" + id + "'");
      make_python_solver(id, reader);
      std::vector<OptionDoc> docs;
      for (const auto& doc : reader.docs())
        docs.push_back({doc.name, doc.default_value, "", doc.description});
      return docs;
    };
    register_solver(SolverInfo{id, family, summary, make, docs});
  }
  declared_options[id] = std::move(specs);
  solvers[py::str(id)] = function;
}

template <typename Getter>
auto with_evaluator(Getter getter) {
  return [getter](const TrialProblem& trial) { return getter(trial.evaluator()); };
}

}  // namespace

void bind_python_solvers(py::module_& module) {
  module.attr("_python_solvers") = py::dict();

  // Leaked on purpose: the types live as long as the interpreter, and a static py::object
  // would be released after it is gone.
  stop_type = new py::exception<StopError>(module, "StopRequested", PyExc_Exception);
  stop_type->doc() =
      "Raised by a TrialProblem when a stop rule of the trial is met; the trial ends with it.";
  budget_type =
      new py::exception<BudgetExhaustedError>(module, "BudgetExhausted", stop_type->ptr());
  budget_type->doc() = "The trial's budget of evaluations is spent.";
  target_type = new py::exception<TargetReachedError>(module, "TargetReached", stop_type->ptr());
  target_type->doc() = "The trial's target value is reached.";
  time_type = new py::exception<TimeLimitError>(module, "TimeLimitReached", stop_type->ptr());
  time_type->doc() = "The trial's max_wall_seconds has passed.";
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const BudgetExhaustedError& error) {
      (*budget_type)(error.what());
    } catch (const TargetReachedError& error) {
      (*target_type)(error.what());
    } catch (const TimeLimitError& error) {
      (*time_type)(error.what());
    } catch (const StopError& error) {
      (*stop_type)(error.what());
    }
  });

  py::class_<TrialProblem>(module, "TrialProblem",
                           "The problem of one trial, as a Python solver sees it: every call "
                           "is an evaluation counted and budgeted by the trial's Evaluator.")
      .def("__call__", &TrialProblem::call, py::arg("x"),
           "The value at x (the penalised value for a constrained problem; +inf for a "
           "non-finite one). Raises StopRequested once a stop rule is met.")
      .def("evaluate_batch", &TrialProblem::evaluate_batch, py::arg("xs"),
           "The values of the rows of an (n, dimension) array: min(n, remaining) points are "
           "evaluated, then StopRequested is raised if a stop rule was met.")
      .def_property_readonly("id",
                             with_evaluator([](const Evaluator& e) { return e.problem_id(); }))
      .def_property_readonly(
          "description", with_evaluator([](const Evaluator& e) { return e.problem_description(); }))
      .def_property_readonly("dimension",
                             with_evaluator([](const Evaluator& e) { return e.dimension(); }))
      .def_property_readonly("lower",
                             with_evaluator([](const Evaluator& e) { return to_numpy(e.lower()); }))
      .def_property_readonly("upper",
                             with_evaluator([](const Evaluator& e) { return to_numpy(e.upper()); }))
      .def_property_readonly(
          "evaluations", [](const TrialProblem& trial) { return trial.evaluator().evaluations(); })
      .def_property_readonly("budget",
                             [](const TrialProblem& trial) { return trial.evaluator().budget(); })
      .def_property_readonly(
          "remaining", [](const TrialProblem& trial) { return trial.evaluator().remaining(); })
      .def_property_readonly("best_f",
                             [](const TrialProblem& trial) { return trial.evaluator().best_f(); })
      .def_property_readonly("best_x", [](const TrialProblem& trial) -> py::object {
        const auto& evaluator = trial.evaluator();
        if (!evaluator.has_best()) return py::none();
        return to_numpy(evaluator.best_x());
      });

  module.def("_register_solver", &register_python_solver, py::arg("id"), py::arg("function"),
             py::arg("summary"), py::arg("family"), py::arg("options"), py::arg("replace"));
}

}  // namespace gfo::python
