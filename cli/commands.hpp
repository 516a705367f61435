// The subcommands of the gfobench program, each group registering itself on the app.
#pragma once

#include <CLI/CLI.hpp>

namespace gfo::cli {

// list problems, describe, eval
void add_problem_commands(CLI::App& app, CLI::App& list);
// list solvers, solve
void add_solver_commands(CLI::App& app, CLI::App& list);
// run, merge
void add_campaign_commands(CLI::App& app);
// compare, report, history
void add_report_commands(CLI::App& app);
// compare-builds (and trial-worker, the command it runs each build as)
void add_compare_builds_commands(CLI::App& app);
// export
void add_export_commands(CLI::App& app);
// studio
void add_studio_command(CLI::App& app);

// A path or address option given as '' (a shell variable left empty): refused, rather than
// read as its default or as the current folder.
inline const CLI::Validator kNotEmpty(
    [](const std::string& value) {
      return value.empty() ? std::string("an empty value; expected a path or name") : std::string();
    },
    "NOT EMPTY");

// Thrown by commands for input the user must correct; main prints it and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace gfo::cli
