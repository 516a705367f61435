// gfobench run: runs a campaign file, or the built-in default campaign, into out/<name>.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <utility>

#include <gfo/campaign/analysis.hpp>
#include <gfo/campaign/campaign_file.hpp>
#include <gfo/campaign/launch.hpp>
#include <gfo/campaign/machine.hpp>
#include <gfo/campaign/merge.hpp>
#include <gfo/campaign/runner.hpp>
#include <gfo/campaign/summary.hpp>
#include <gfo/common/files.hpp>
#include <gfo/common/text_table.hpp>
#include "cli/commands.hpp"
#include "cli/interrupt_scope.hpp"

namespace gfo::cli {

namespace {

struct RunArguments {
  std::string campaign_file;  // empty: the built-in default
  unsigned jobs = 0;
  std::string out_dir;  // empty: out/<campaign name>
  bool print_default = false;
};

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto total = static_cast<long long>(std::lround(seconds));
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%lldh%02lldm", total / 3600, total / 60 % 60);
  else if (total >= 60)
    std::snprintf(text, sizeof text, "%lldm%02llds", total / 60, total % 60);
  else if (seconds >= 10)
    std::snprintf(text, sizeof text, "%llds", total);
  else
    std::snprintf(text, sizeof text, "%.1fs", seconds);
  return text;
}

// A bar redrawn in place on a terminal; on a pipe or file, a line every few percent.
class ProgressPrinter {
 public:
  ProgressPrinter() : terminal_(isatty(STDERR_FILENO) != 0) {}

  void operator()(const campaign::ProgressUpdate& update) {
    const bool failed =
        update.trial != nullptr && update.trial->run.termination == Termination::failed;
    if (failed) {
      if (terminal_) std::fputs("\r\033[K", stderr);
      std::fprintf(stderr, "gfobench: trial failed: %s on %s, repetition %llu: %s\n",
                   update.trial->label.c_str(), update.trial->problem().c_str(),
                   static_cast<unsigned long long>(update.trial->repetition),
                   update.trial->run.message.c_str());
    }
    const double remaining = campaign::estimated_seconds_left(update);
    const int percent = static_cast<int>(100 * update.done / update.total);
    if (terminal_) {
      if (update.done != update.total && update.elapsed_seconds - last_draw_seconds_ < 0.1 &&
          update.trial != nullptr)
        return;
      last_draw_seconds_ = update.elapsed_seconds;
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(kWidth * update.done / update.total);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kWidth, '.');
      std::fprintf(stderr, "\r\033[K[%s] %zu/%zu trials %3d%%  elapsed %s  left ~%s", bar.c_str(),
                   update.done, update.total, percent,
                   duration_text(update.elapsed_seconds).c_str(), duration_text(remaining).c_str());
      if (update.done == update.total) std::fputc('\n', stderr);
      std::fflush(stderr);
      drawn_ = true;
      return;
    }
    const std::size_t step = std::max<std::size_t>(1, update.total / 50);  // every 2 %
    if (update.trial != nullptr && update.done != update.total && update.done - last_line_ < step)
      return;
    last_line_ = update.done;
    std::fprintf(stderr, "gfobench: %zu/%zu trials (%d%%), elapsed %s, about %s left\n",
                 update.done, update.total, percent, duration_text(update.elapsed_seconds).c_str(),
                 duration_text(remaining).c_str());
  }

  // Ends a bar left mid-line (after an interruption).
  void finish() {
    if (terminal_ && drawn_) std::fputc('\n', stderr);
  }

 private:
  bool terminal_;
  bool drawn_ = false;
  double last_draw_seconds_ = -1.0;
  std::size_t last_line_ = 0;
};

std::string share_text(double share) {
  return std::isnan(share) ? "-" : format_significant(100.0 * share, 3) + "%";
}

void print_summary(const std::vector<campaign::SummaryRow>& rows) {
  std::string problem;
  std::unique_ptr<TextTable> table;
  auto flush = [&] {
    if (!table) return;
    std::cout << "\n" << problem << "\n";
    table->print(std::cout);
  };
  for (const auto& row : rows) {
    if (!table || row.problem != problem) {
      flush();
      problem = row.problem;
      std::vector<std::string> header = {"solver", "trials", "failed", "best f median", "q1", "q3"};
      for (const auto& target : row.targets)
        header.push_back("f<=" + format_significant(target.target, 6));
      header.insert(header.end(), {"wall s (median)", "objective share"});
      table = std::make_unique<TextTable>(header);
    }
    std::vector<std::string> cells = {row.solver_label,
                                      std::to_string(row.trials),
                                      std::to_string(row.failures),
                                      format_significant(row.best_f_median, 6),
                                      format_significant(row.best_f_q1, 6),
                                      format_significant(row.best_f_q3, 6)};
    for (const auto& target : row.targets)
      cells.push_back(std::to_string(std::lround(100.0 * target.success_rate)) + "% " +
                      (target.ert ? format_significant(*target.ert, 3) : "-"));
    cells.push_back(format_significant(row.wall_seconds_median, 3));
    cells.push_back(share_text(row.objective_share));
    table->add(std::move(cells));
  }
  flush();
  if (!rows.empty())
    std::cout << "\nf<=t: share of trials whose best f reached t, and ERT (expected evaluations to "
                 "reach t: evaluations of all trials until they reached t or ended, divided by "
                 "the successes)\n";
}

campaign::CampaignSpec read_spec(const RunArguments& arguments) {
  return arguments.campaign_file.empty() ? campaign::default_campaign()
                                         : campaign::read_campaign_file(arguments.campaign_file);
}

// COCO's summary of a BBOB campaign instead of one table per instance: per solver and
// dimension, the runtime ECDF at the budget (share of (function, target) pairs solved) and the
// functions on which some trial reached the final target. False when it is not one.
bool print_bbob_summary(const campaign::ResultSet& results) {
  const campaign::Analysis analysis = campaign::analyze(results);
  const auto bbob = campaign::analyze_bbob(results, analysis);
  if (!bbob) return false;
  std::vector<std::string> header = {"solver"};
  for (const std::size_t d : bbob->dimensions) {
    header.push_back(std::to_string(d) + "-D pairs solved");
    header.push_back(std::to_string(d) + "-D functions to final target");
  }
  TextTable table(header);
  for (const auto& solver : bbob->solvers) {
    std::vector<std::string> cells = {solver};
    for (const std::size_t d : bbob->dimensions) {
      const double budget_per_d =
          static_cast<double>(campaign::trial_budget(results.campaign, d)) / static_cast<double>(d);
      cells.push_back(
          share_text(bbob->runtime_ecdf(solver, d, bbob->functions, {budget_per_d})[0]));
      std::size_t solved = 0, present = 0;
      for (const int f : bbob->functions)
        if (const auto* sample = bbob->find(solver, f, d)) {
          ++present;
          solved += sample->back().successes > 0 ? 1 : 0;
        }
      cells.push_back(std::to_string(solved) + " of " + std::to_string(present));
    }
    table.add(std::move(cells));
  }
  std::cout << "\nCOCO's view (" << bbob->functions.size() << " BBOB functions, "
            << bbob->precisions.size() << " targets per function)\n";
  table.print(std::cout);
  std::cout << "\npairs solved: the runtime ECDF at the budget, the share of (function, target) "
               "pairs reached, each pair by the share of its simulated runtimes (COCO's "
               "restarts of the trials that did not reach it); functions to final target: "
               "those where a trial reached f_opt + "
            << format_significant(bbob->precisions.back(), 3)
            << ". summary.csv has every instance and target; 'gfobench report' the ECDFs and "
               "ERTs.\n";
  return true;
}

// What the reporting process says once the campaign ran or stopped; the exit status.
int report_run(const campaign::CampaignRun& outcome, const std::filesystem::path& out_dir,
               ProgressPrinter& printer) {
  if (!outcome.complete) {
    printer.finish();
    std::cerr << "gfobench: interrupted: " << outcome.results.trials.size() << " of "
              << outcome.total << " trials are kept in " << outcome.journal.string()
              << ".\nRun the same command again (same campaign and --out) to resume.\n";
    return 130;
  }
  if (outcome.resumed != 0)
    std::cerr << "gfobench: resumed " << outcome.resumed << " trials from "
              << outcome.journal.string() << "\n";
  if (!print_bbob_summary(outcome.results)) print_summary(campaign::summarize(outcome.results));
  std::cout << "\nwritten: " << (out_dir / "results.json").string() << ", "
            << (out_dir / "summary.csv").string() << "\n";
  return 0;
}

int run(const RunArguments& arguments) {
  campaign::Job job;
  const campaign::CampaignSpec spec = job.read([&arguments] {
    campaign::CampaignSpec read = read_spec(arguments);
    if (arguments.print_default && !arguments.campaign_file.empty())
      throw UsageError("--print-default takes no campaign file (it prints the built-in one)");
    return read;
  });
  if (arguments.print_default) {
    if (job.reporting()) std::cout << campaign::to_toml(spec);
    return 0;
  }
  campaign::RunnerOptions options;
  options.out_dir = arguments.out_dir.empty() ? std::filesystem::path("out") / spec.name
                                              : std::filesystem::path(arguments.out_dir);
  options.jobs = arguments.jobs;
  ProgressPrinter printer;
  if (job.reporting())
    std::cerr << "gfobench: campaign '" << spec.name << "' (" << spec.file
              << "): " << spec.trial_count() << " trials into " << options.out_dir.string()
              << (job.under_mpi() ? " on " + std::to_string(job.ranks()) + " MPI ranks" : "")
              << "\n";
  campaign::CampaignRun outcome;
  {
    const InterruptScope interrupts;
    options.progress = [&printer, &interrupts](const campaign::ProgressUpdate& update) {
      printer(update);
      if (update.done == update.total) interrupts.writing_results();
    };
    options.warning = [&printer](const std::string& warning) {
      printer.finish();
      std::cerr << "gfobench: warning: " << warning << '\n';
    };
    options.stop = interrupts.stop();
    try {
      outcome = campaign::launch(job, spec, options);
    } catch (...) {
      printer.finish();
      throw;
    }
  }
  if (!job.reporting()) return outcome.complete ? 0 : 130;
  return report_run(outcome, options.out_dir, printer);
}

struct MergeArguments {
  std::vector<std::string> sets;
  std::string out_dir;
};

void run_merge(const MergeArguments& arguments) {
  std::vector<campaign::NamedResults> sets;
  for (const auto& path : arguments.sets) {
    try {
      sets.push_back({path, campaign::load_results(path)});
    } catch (const std::exception& error) {
      throw UsageError(error.what());
    }
  }
  campaign::ResultSet merged;
  try {
    merged = campaign::merge_results(sets);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  const std::filesystem::path out = arguments.out_dir;
  for (const char* existing : {"results.json", "journal.jsonl"})
    if (std::filesystem::exists(out / existing))
      throw UsageError((out / existing).string() +
                       " exists; merge writes into a new or empty folder (give another --out)");
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw UsageError(out.string() + ": cannot be created (" + error.message() + ")");
  campaign::save_results_atomically(merged, out / "results.json");
  write_file_atomically(out / "summary.csv", campaign::summary_csv(campaign::summarize(merged)));
  if (const auto warning = campaign::mixed_machines_warning(merged))
    std::cerr << "gfobench: warning: " << out.string() << ": " << *warning << '\n';
  std::cout << "merged " << merged.trials.size() << " trials of " << sets.size()
            << " result sets into " << (out / "results.json").string() << ", "
            << (out / "summary.csv").string() << "\n";
}

}  // namespace

void add_campaign_commands(CLI::App& app) {
  auto arguments = std::make_shared<RunArguments>();
  auto* command = app.add_subcommand(
      "run", "run a campaign (problems x solvers x repetitions); resumes an interrupted one");
  command->add_option("campaign", arguments->campaign_file,
                      "campaign file (TOML); without it, the built-in default campaign");
  command->add_option("--jobs,-j", arguments->jobs,
                      "trials run at once (default: the number of cores)");
  command
      ->add_option("--out,-o", arguments->out_dir,
                   "output folder (default: out/<campaign name>); rerun with the same folder "
                   "to resume")
      ->check(kNotEmpty);
  command->add_flag("--print-default", arguments->print_default,
                    "print the built-in default campaign as a campaign file and exit");
  command->callback([arguments] {
    int status = 0;
    try {
      status = run(*arguments);
    } catch (const campaign::FailedElsewhere&) {
      throw CLI::RuntimeError(2);  // rank 0 reports the error
    }
    if (status != 0) {
      std::cout.flush();
      std::exit(status);
    }
  });

  auto merge = std::make_shared<MergeArguments>();
  auto* merge_command = app.add_subcommand(
      "merge",
      "join result sets of one experiment run in parts (several jobs or machines): trials in "
      "several sets must be identical, together they must cover the whole campaign");
  merge_command->add_option("SETS", merge->sets, "result files or folders (two or more)")
      ->required()
      ->expected(2, -1);
  merge_command->add_option("--out,-o", merge->out_dir, "folder of the merged results.json")
      ->check(kNotEmpty)
      ->required();
  merge_command->callback([merge] { run_merge(*merge); });
}

}  // namespace gfo::cli
