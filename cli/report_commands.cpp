// compare, report and history: reading result sets back (report/).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

#include <gfo/campaign/results.hpp>
#include <gfo/common/files.hpp>
#include <gfo/report/compare.hpp>
#include <gfo/report/history.hpp>
#include <gfo/report/html_report.hpp>
#include "cli/commands.hpp"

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
    write_file_atomically(arguments.out, text);
    const int status = report::exit_status(comparison);
    std::cout << (status == report::kCompareRegression
                      ? std::to_string(comparison.regressions()) + " regression(s)"
                  : status == report::kCompareInconclusive
                      ? std::string("inconclusive: too few trials, or pairs missing, to tell")
                      : std::string("no regression"))
              << "; see " << arguments.out << '\n';
  }
  // The exit status tells scripts and CI the verdict (1 regressed, 3 inconclusive);
  // RuntimeError exits quietly with it.
  if (const int status = report::exit_status(comparison); status != 0)
    throw CLI::RuntimeError(status);
}

struct ReportArguments {
  std::string results;
  std::string out;
  std::string gnuplot = "gnuplot";
};

void run_report(const ReportArguments& arguments) {
  const campaign::ResultSet results = load(arguments.results);
  // Default: beside the results, RESULTS_FOLDER/report.
  std::filesystem::path folder = arguments.results;
  if (!std::filesystem::is_directory(folder)) folder = folder.parent_path();
  report::ReportOptions options;
  options.out_dir =
      arguments.out.empty() ? folder / "report" : std::filesystem::path(arguments.out);
  options.gnuplot = arguments.gnuplot;
  options.source = arguments.results;
  const report::ReportOutput output = report::write_report(results, options);
  std::cout << "wrote " << output.index.string() << " (" << output.images.size() << " images)\n";
  for (const auto& note : output.notes)
    std::cout << "note: " << note << '\n';
}

struct HistoryArguments {
  std::vector<std::string> files;
  std::string problem, solver;
  std::string metric = "median_best_f";
  std::string plot = "history.png";
  bool no_plot = false;
  std::string gnuplot = "gnuplot";
};

void run_history(const HistoryArguments& arguments) {
  report::HistoryQuery query;
  try {
    query.metric = report::HistoryMetric::parse(arguments.metric);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  if (!arguments.problem.empty()) query.problem = arguments.problem;
  if (!arguments.solver.empty()) query.solver = arguments.solver;
  std::vector<report::NamedResultSet> sets;
  for (const auto& file : arguments.files)
    sets.push_back({file, load(file)});
  report::History history;
  try {
    history = report::build_history(sets, query);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  std::cout << report::format_text(history);
  if (!arguments.no_plot) {
    report::plot_history(history, arguments.plot, arguments.gnuplot);
    std::cout << "plot: " << arguments.plot << '\n';
  }
}

}  // namespace

void add_report_commands(CLI::App& app) {
  auto compare = std::make_shared<CompareArguments>();
  auto* command = app.add_subcommand(
      "compare",
      "compare two result sets of one campaign: per problem and solver, the change in quality "
      "and time, Mann-Whitney U tests with Holm's correction. Exit status: 0 no regression; "
      "1 regression (a significant worsening, or trials that succeeded in BASE failing or "
      "finding no feasible point in NEW); 2 bad input (usage, unreadable or inconsistent "
      "results, different budgets); 3 inconclusive (no regression found, but at these "
      "repetition counts some test cannot reach significance after Holm's correction). Times "
      "measured on different machines (CPU, cores, OS, compiler, flags, libraries) are shown "
      "but never a regression unless --compare-times-across-machines; so are times measured "
      "under different conditions (the load and calibration recorded through each run; see "
      "results/README.md) unless --compare-times-across-conditions");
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
  command
      ->add_option("--tie-tolerance", compare->options.tie_tolerance,
                   "relative tolerance within which two values tie in the rank tests; a "
                   "measure whose values all tie is identical")
      ->capture_default_str();
  command->add_flag("--compare-times-across-machines",
                    compare->options.compare_times_across_machines,
                    "test times even when BASE and NEW ran on different machines");
  command->add_flag("--compare-times-across-conditions",
                    compare->options.compare_times_across_conditions,
                    "test times even when BASE and NEW ran under different conditions (load, "
                    "calibration) or one has none recorded");
  command->add_option("--out", compare->out, "write the output to this file instead")
      ->check(kNotEmpty);
  command->callback([compare] { run_compare(*compare); });

  auto report_arguments = std::make_shared<ReportArguments>();
  auto* report_command = app.add_subcommand(
      "report",
      "write an HTML report of a result set: convergence plots, runtime ECDFs, ERT and success "
      "rates, win rates, robot force fields, 2-D landscapes (needs gnuplot)");
  report_command->add_option("RESULTS", report_arguments->results, "result file or folder")
      ->required();
  report_command
      ->add_option("--out", report_arguments->out,
                   "folder of index.html and its images (default: RESULTS_FOLDER/report)")
      ->check(kNotEmpty);
  report_command->add_option("--gnuplot", report_arguments->gnuplot, "gnuplot program")
      ->capture_default_str();
  report_command->callback([report_arguments] { run_report(*report_arguments); });

  auto history = std::make_shared<HistoryArguments>();
  auto* history_command = app.add_subcommand(
      "history", "a metric across result files ordered by date and commit, as a table and a plot");
  history_command->add_option("FILES", history->files, "result files or folders")->required();
  history_command->add_option("--problem", history->problem, "only this problem id");
  history_command->add_option("--solver", history->solver, "only this solver label");
  history_command
      ->add_option("--metric", history->metric,
                   "median_best_f, median_wall_seconds, success_rate:TARGET, "
                   "seconds_per_evaluation, calibrated_per_evaluation (times in evaluations of "
                   "the reference objective of each set's conditions) or instructions:WORKLOAD "
                   "(from an instructions.json beside each results.json)")
      ->capture_default_str();
  history_command->add_option("--plot", history->plot, "PNG file of the plot")
      ->capture_default_str();
  history_command->add_flag("--no-plot", history->no_plot, "print the table only");
  history_command->add_option("--gnuplot", history->gnuplot, "gnuplot program")
      ->capture_default_str();
  history_command->callback([history] { run_history(*history); });
}

}  // namespace gfo::cli
