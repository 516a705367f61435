#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <gfo/common/text_table.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/solvers/evaluator.hpp>
#include "cli/commands.hpp"

namespace gfo::cli {

namespace {

void list_problems() {
  TextTable table({"id", "dim", "best known", "description"});
  for (const auto& id : listed_problem_ids()) {
    const Problem problem = make_problem(id);
    table.add({problem.id, std::to_string(problem.dimension()),
               problem.best_known ? format_significant(problem.best_known->value, 8) : "-",
               problem.description});
  }
  table.print(std::cout);
  std::cout << "\nScalable families take any dimension in the id (rastrigin-N); a problem's "
               "parameters follow a colon (see 'gfobench describe ID').\n";
}

void describe(const std::string& id) {
  const Problem problem = make_problem(id);
  std::cout << problem.id << ": " << problem.description << "\n"
            << "source: " << problem.source << "\n"
            << "dimension: " << problem.dimension() << "\n";
  if (problem.is_constrained())
    std::cout << "constraints: " << problem.num_constraints << " inequalities g(x) <= 0\n";
  TextTable variables({"variable", "unit", "lower", "upper", "best known"});
  for (std::size_t i = 0; i < problem.dimension(); ++i) {
    const bool known = problem.best_known && !problem.best_known->x.empty();
    variables.add({problem.variables[i].name,
                   problem.variables[i].unit.empty() ? "-" : problem.variables[i].unit,
                   format_significant(problem.lower[i], 8), format_significant(problem.upper[i], 8),
                   known ? format_significant(problem.best_known->x[i], 10) : "-"});
  }
  variables.print(std::cout);
  if (problem.best_known) {
    std::printf("best known value: %.10g (%s)\n", problem.best_known->value,
                problem.best_known->how_found.c_str());
  } else {
    std::cout << "best known value: unknown\n";
  }
  if (problem.lower_bound) std::printf("lower bound: %.10g\n", *problem.lower_bound);
  const auto docs = problem_parameter_docs(id);
  if (!docs.empty()) {
    std::cout << "\nparameters (append as " << id.substr(0, id.find(':'))
              << ":name=value,name=value):\n";
    TextTable parameters({"name", "default", "meaning"});
    for (const auto& doc : docs)
      parameters.add({doc.name, doc.default_value, doc.description});
    parameters.print(std::cout);
  }
}

void evaluate(const std::string& id, std::vector<std::string> coordinates) {
  // `eval ID -- -1 2` (so that -1 is not read as an option) hands the separator on with the
  // coordinates; it is not one of them.
  if (const auto separator = std::find(coordinates.begin(), coordinates.end(), "--");
      separator != coordinates.end())
    coordinates.erase(separator);
  const Problem problem = make_problem(id);
  if (coordinates.size() != problem.dimension())
    throw UsageError("problem '" + problem.id + "' has dimension " +
                     std::to_string(problem.dimension()) + " but " +
                     std::to_string(coordinates.size()) + " coordinates were given");
  std::vector<double> x(coordinates.size());
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const std::string& text = coordinates[i];
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x[i]);
    if (error != std::errc() || end != text.data() + text.size())
      throw UsageError("coordinate " + std::to_string(i + 1) + " (" + problem.variables[i].name +
                       ") is '" + text + "'; expected a number");
  }
  check_point(problem, x);
  const double f = problem.objective(x);  // raw: a NaN outside the model's domain shows as nan
  std::vector<double> g(problem.num_constraints);
  if (problem.is_constrained()) problem.constraints(x, g);
  for (std::size_t i = 0; i < g.size(); ++i)
    std::printf("g%zu = %.17g%s\n", i + 1, g[i], g[i] > 0 ? " (violated)" : "");
  std::printf("%s\n%.17g\n", problem.id.c_str(), f);
}

}  // namespace

void add_problem_commands(CLI::App& app, CLI::App& list) {
  list.add_subcommand("problems", "list the problems: id, dimension, best known value")
      ->callback(list_problems);

  auto* describe_command = app.add_subcommand("describe", "describe one problem");
  auto describe_id = std::make_shared<std::string>();
  describe_command->add_option("problem", *describe_id, "problem id")->required();
  describe_command->callback([describe_id] { describe(*describe_id); });

  auto* eval_command = app.add_subcommand("eval", "evaluate a problem at a point");
  auto eval_id = std::make_shared<std::string>();
  auto coordinates = std::make_shared<std::vector<std::string>>();
  eval_command->add_option("problem", *eval_id, "problem id")->required();
  eval_command->add_option("x", *coordinates, "the coordinates x1 ... xn");
  eval_command->positionals_at_end();
  eval_command->callback([eval_id, coordinates] { evaluate(*eval_id, *coordinates); });
}

}  // namespace gfo::cli
