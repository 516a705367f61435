#include <gfo/cli/command_line.hpp>

#include <iostream>
#include <optional>

#include <gfo/common/suggest.hpp>
#include "cli/commands.hpp"

namespace gfo::cli {

namespace {

constexpr const char* kExitStatuses =
    "Exit status: 0 done; 1 compare found a regression; 2 bad input or an error (the message "
    "says which; every usage or parse error of every command); 3 solve ran and the trial "
    "failed; 130 run was interrupted (the same command resumes it).";

// The message for a command word that is not one of `app`'s subcommands, or nullopt. CLI11
// would only say that an argument was not expected.
std::optional<std::string> unknown_command(CLI::App& app, int argc, char** argv, int first,
                                           const std::string& path) {
  for (int i = first; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word.front() == '-') continue;  // an option (--help) or its value
    std::vector<std::string> names;
    for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
      names.push_back(command->get_name());
      if (command->check_name(word)) {
        if (command->get_require_subcommand_min() == 0) return std::nullopt;
        return unknown_command(*command, argc, argv, i + 1, path + " " + word);
      }
    }
    return "unknown command '" + word + "'; the commands of '" + path +
           "' are: " + join_alternatives(names) +
           " (closest: " + join_alternatives(closest_matches(word, names)) + "). Run '" + path +
           " --help' for more";
  }
  return std::nullopt;
}

}  // namespace

int run_command_line(int argc, char** argv) {
  CLI::App app{"gfobench: a benchmark suite for gradient-free global optimisation"};
  app.footer(kExitStatuses);
  app.require_subcommand(1);
  CLI::App* list = app.add_subcommand("list", "list problems or solvers");
  list->require_subcommand(1);
  cli::add_problem_commands(app, *list);
  cli::add_solver_commands(app, *list);
  cli::add_campaign_commands(app);
  cli::add_report_commands(app);
  cli::add_compare_builds_commands(app);
  cli::add_export_commands(app);
  cli::add_studio_command(app);
  if (const auto unknown = unknown_command(app, argc, argv, 1, "gfobench")) {
    std::cerr << "gfobench: error: " << *unknown << '\n';
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& status) {
    return status.get_exit_code();  // a command's own status (compare: 1, solve: 3), quietly
  } catch (const CLI::ParseError& error) {
    // Help prints and exits 0; every other parse error prints its message and exits 2, the
    // status of bad input, whatever code CLI11 gives it.
    return app.exit(error) == 0 ? 0 : 2;
  } catch (const std::exception& error) {
    std::cerr << "gfobench: error: " << error.what() << '\n';
    return 2;
  }
  return 0;
}

}  // namespace gfo::cli
