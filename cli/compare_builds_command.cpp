// gfobench compare-builds: two builds on the same trials, interleaved, times compared trial by
// trial (campaign/paired_runner.hpp, report/compare_builds.hpp); and trial-worker, the hidden
// command each build runs as a worker for it.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include <gfo/campaign/campaign_file.hpp>
#include <gfo/campaign/paired_runner.hpp>
#include <gfo/campaign/runner.hpp>
#include <gfo/common/files.hpp>
#include <gfo/report/compare_builds.hpp>
#include "cli/commands.hpp"

namespace gfo::cli {

namespace {

struct BuildsArguments {
  std::string old_program, new_program;
  std::string campaign_file;  // empty: the default campaign
  unsigned jobs = 0;
  std::string out_dir = "out/compare-builds";
  std::string format = "text";
  report::BuildsOptions options;
};

campaign::CampaignSpec read_spec(const std::string& campaign_file) {
  return campaign_file.empty() ? campaign::default_campaign()
                               : campaign::read_campaign_file(campaign_file);
}

std::filesystem::path checked_program(const std::string& path, const char* which) {
  std::error_code error;
  const auto absolute = std::filesystem::absolute(path, error);
  if (error || !std::filesystem::is_regular_file(absolute) || ::access(absolute.c_str(), X_OK) != 0)
    throw UsageError(std::string(which) + " is '" + path +
                     "', which is not an executable file; expected a gfobench program, such "
                     "as build/cli/gfobench of each build");
  return absolute;
}

void run_compare_builds(const BuildsArguments& arguments) {
  try {
    arguments.options.validate();
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  campaign::PairedRunOptions options;
  options.old_program = checked_program(arguments.old_program, "OLD");
  options.new_program = checked_program(arguments.new_program, "NEW");
  if (!arguments.campaign_file.empty())
    options.campaign_file = std::filesystem::absolute(arguments.campaign_file).string();
  options.jobs = arguments.jobs;
  campaign::CampaignSpec spec = read_spec(arguments.campaign_file);
  campaign::build_checked_solvers(spec);  // the resolved options the results record
  const bool terminal = isatty(STDERR_FILENO) != 0;
  std::size_t last_percent = 101;
  options.progress = [&](std::size_t done, std::size_t total) {
    const std::size_t percent = 100 * done / total;
    if (percent == last_percent && done != total) return;
    last_percent = percent;
    if (terminal)
      std::cerr << "\rgfobench: " << done << "/" << total << " trial pairs"
                << (done == total ? "\n" : "") << std::flush;
    else if (percent % 10 == 0)
      std::cerr << "gfobench: " << done << "/" << total << " trial pairs\n";
  };
  std::cerr << "gfobench: campaign '" << spec.name << "': " << spec.trial_count()
            << " trials, each run by OLD and NEW back to back\n";
  const campaign::PairedRun run = campaign::run_paired(spec, options);
  const std::filesystem::path out(arguments.out_dir);
  for (const char* side : {"old", "new"}) {
    std::error_code error;
    std::filesystem::create_directories(out / side, error);
    if (error)
      throw std::runtime_error((out / side).string() + ": cannot be created (" + error.message() +
                               ")");
  }
  campaign::save_results_atomically(run.old_results, out / "old" / "results.json");
  campaign::save_results_atomically(run.new_results, out / "new" / "results.json");
  const report::BuildsComparison comparison =
      report::compare_builds(run.old_results, run.new_results, run.old_first, arguments.options,
                             arguments.old_program, arguments.new_program);
  write_file_atomically(out / "comparison.json", report::to_json(comparison).dump(2) + "\n");
  if (arguments.format == "md")
    std::cout << report::format_markdown(comparison);
  else if (arguments.format == "json")
    std::cout << report::to_json(comparison).dump(2) << "\n";
  else
    std::cout << report::format_text(comparison);
  std::cout.flush();
  const int status = report::exit_status(comparison);
  if (status != report::kCompareNoRegression) throw CLI::RuntimeError(status);
}

}  // namespace

void add_compare_builds_commands(CLI::App& app) {
  auto arguments = std::make_shared<BuildsArguments>();
  auto* command = app.add_subcommand(
      "compare-builds",
      "run the same trials with two gfobench builds, interleaved (each trial by both, back to "
      "back on one core, in ABBA order), and compare them: quality as compare does, times "
      "trial by trial (Wilcoxon signed-rank test of the log ratios, Hodges-Lehmann ratio with "
      "its interval), over all trials and per problem and solver. Exit status as compare's: 0 "
      "no regression; 1 regression; 2 bad input; 3 inconclusive");
  command->add_option("OLD", arguments->old_program, "the reference build's gfobench program")
      ->required();
  command->add_option("NEW", arguments->new_program, "the gfobench program to check")->required();
  command->add_option("CAMPAIGN", arguments->campaign_file,
                      "campaign file (TOML); without it, the built-in default campaign");
  command->add_option("--jobs,-j", arguments->jobs,
                      "trial pairs run at once, one core each (default: the number of cores)");
  command
      ->add_option("--out,-o", arguments->out_dir,
                   "folder for old/results.json, new/results.json and comparison.json")
      ->capture_default_str()
      ->check(kNotEmpty);
  command->add_option("--format", arguments->format, "output: text (terminal), md, json")
      ->check(CLI::IsMember({"text", "md", "json"}))
      ->capture_default_str();
  command->add_option("--alpha", arguments->options.alpha, "family-wise error rate (Holm)")
      ->capture_default_str();
  command
      ->add_option("--time-ratio", arguments->options.time_ratio,
                   "NEW / OLD time ratio above which a significant slowdown is a regression")
      ->capture_default_str();
  command->add_option("--confidence", arguments->options.confidence, "of the ratio intervals")
      ->capture_default_str();
  command->callback([arguments] { run_compare_builds(*arguments); });

  auto campaign_file = std::make_shared<std::string>();
  auto* worker = app.add_subcommand(
      "trial-worker",
      "(for compare-builds) run trials of a campaign by index: indices on standard input, one "
      "a line; each trial as a JSON line on standard output");
  worker->group("");  // not listed: a protocol, not a command for people
  worker->add_option("CAMPAIGN", *campaign_file, "campaign file; without it, the default");
  worker->callback([campaign_file] {
    campaign::run_trial_worker(read_spec(*campaign_file), std::cin, std::cout);
  });
}

}  // namespace gfo::cli
