// gfobench: problems, solvers and campaigns for gradient-free global optimisation.
#include <iostream>

#include "bench/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gfobench: a benchmark suite for gradient-free global optimisation"};
  app.require_subcommand(1);
  CLI::App* list = app.add_subcommand("list", "list problems or solvers");
  list->require_subcommand(1);
  gfo::cli::add_problem_commands(app, *list);
  gfo::cli::add_solver_commands(app, *list);
  gfo::cli::add_campaign_commands(app);
  gfo::cli::add_report_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    std::cerr << "gfobench: error: " << error.what() << '\n';
    return 2;
  }
  return 0;
}
