// compare, report and history: reading result sets back (bench/report/).
#include <fstream>
#include <iostream>
#include <memory>

#include "bench/campaign/results.hpp"
#include "bench/cli/commands.hpp"
#include "bench/report/compare.hpp"

namespace gfo::cli {

namespace {

struct CompareArguments {
  std::string base, next;
  std::string format = "text";
  std::string out;
  report::CompareOptions options;
};

campaign::ResultSet load(const std::string& path) {
  try {
    return campaign::load_results(path);
  } catch (const std::exception& error) {
    throw UsageError(error.what());
  }
}

void run_compare(const CompareArguments& arguments) {
  const campaign::ResultSet base = load(arguments.base);
  const campaign::ResultSet next = load(arguments.next);
  report::Comparison comparison;
  try {
    comparison =
        report::compare_results(base, next, arguments.options, arguments.base, arguments.next);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  std::string text;
  if (arguments.format == "md")
    text = report::format_markdown(comparison);
  else if (arguments.format == "json")
    text = report::to_json(comparison).dump(2) + "\n";
  else
    text = report::format_text(comparison);
  if (arguments.out.empty()) {
    std::cout << text;
  } else {
    std::ofstream out(arguments.out);
    out << text;
    if (!out) throw UsageError("could not write '" + arguments.out + "'");
    std::cout << (comparison.regressions() ? std::to_string(comparison.regressions()) +
                                                 " regression(s); see " + arguments.out
                                           : "no regression")
              << '\n';
  }
  // Exit status 1 says "regressed" to scripts and CI; RuntimeError exits quietly with it.
  if (comparison.regressions() > 0) throw CLI::RuntimeError(1);
}

}  // namespace

void add_report_commands(CLI::App& app) {
  auto compare = std::make_shared<CompareArguments>();
  auto* command = app.add_subcommand(
      "compare",
      "compare two result sets of one campaign: per problem and solver, the change in quality "
      "and time, Mann-Whitney U tests with Holm's correction; exit status 0 when nothing "
      "regressed, 1 when something did, 2 on bad input");
  command->add_option("BASE", compare->base, "result file or folder of the reference run")
      ->required();
  command->add_option("NEW", compare->next, "result file or folder of the run to check")
      ->required();
  command->add_option("--format", compare->format, "output: text (terminal), md, json")
      ->check(CLI::IsMember({"text", "md", "json"}))
      ->capture_default_str();
  command
      ->add_option("--alpha", compare->options.alpha,
                   "family-wise significance level after Holm's correction")
      ->capture_default_str();
  command
      ->add_option("--time-ratio", compare->options.time_ratio,
                   "median(NEW) / median(BASE) of a time above which it regresses")
      ->capture_default_str();
  command->add_option("--out", compare->out, "write the output to this file instead");
  command->callback([compare] { run_compare(*compare); });
}

}  // namespace gfo::cli
