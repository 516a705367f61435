#include <gfo/campaign/runner.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include <gfo/campaign/footprint.hpp>
#include <gfo/campaign/machine.hpp>
#include <gfo/campaign/statistics.hpp>
#include <gfo/campaign/summary.hpp>
#include <gfo/common/files.hpp>
#include <gfo/common/json_parse.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/solvers/registry.hpp>

namespace gfo::campaign {

namespace {

constexpr const char* kJournalFormat = "gfobench-journal/1";

// The build that runs the trials is part of the header: a journal is resumed only by the same
// executable (its fingerprint, not the state of the source tree), so one result set never
// mixes trials of two builds.
nlohmann::json build_identity() {
  const nlohmann::json machine = machine_info();
  nlohmann::json build;
  for (const char* key : {"executable_fingerprint", "compiler", "compiler_flags", "build_type"})
    build[key] = machine.value(key, nlohmann::json());
  return build;
}

nlohmann::json journal_header(const CampaignSpec& spec) {
  return {
      {"journal", kJournalFormat}, {"campaign", identity_json(spec)}, {"build", build_identity()}};
}

std::string short_text(const nlohmann::json& value) {
  if (value.is_null()) return "absent";
  std::string text = value.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

// Up to three paths where the journal's campaign and this one differ, with both values.
void find_differences(const nlohmann::json& journal, const nlohmann::json& current,
                      const std::string& path, std::vector<std::string>& found) {
  if (found.size() >= 3 || journal == current) return;
  const auto prefix = path.empty() ? path : path + ".";
  if (journal.is_object() && current.is_object()) {
    for (const auto& [key, value] : current.items())
      find_differences(journal.contains(key) ? journal.at(key) : nlohmann::json(), value,
                       prefix + key, found);
    for (const auto& [key, value] : journal.items())
      if (!current.contains(key)) find_differences(value, nlohmann::json(), prefix + key, found);
    return;
  }
  if (journal.is_array() && current.is_array() && journal.size() == current.size()) {
    for (std::size_t i = 0; i < current.size(); ++i) {
      // Solvers are named by label rather than by position.
      const bool labelled = current[i].is_object() && current[i].contains("label");
      const std::string item =
          labelled ? current[i].at("label").get<std::string>() : std::to_string(i);
      find_differences(journal[i], current[i], path + "[" + item + "]", found);
    }
    return;
  }
  found.push_back(path + " (journal: " + short_text(journal) + ", now: " + short_text(current) +
                  ")");
}

std::string differences(const nlohmann::json& journal, const nlohmann::json& current) {
  std::vector<std::string> found;
  find_differences(journal, current, "", found);
  std::string text;
  for (const auto& difference : found)
    text += (text.empty() ? "" : "; ") + difference;
  return text.empty() ? "its header" : text;
}

std::string errno_text(int error) {
  return std::strerror(error);
}

// A file descriptor closed on destruction.
class Descriptor {
 public:
  explicit Descriptor(int fd = -1) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// The output folder itself, held with flock for the whole run: a second run into the same
// folder (also through a symlink) is refused at once instead of interleaving its journal lines
// with the first one's. The lock is on the folder's descriptor, not on a file in it, so that no
// file deleted from the folder lets a second run in. The kernel drops the lock when the
// process ends, however it ends, so a crashed run leaves no stale lock.
std::unique_ptr<Descriptor> lock_output_folder(const std::filesystem::path& out_dir) {
  auto lock =
      std::make_unique<Descriptor>(::open(out_dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (lock->get() < 0)
    throw std::runtime_error(out_dir.string() + ": cannot be opened (" + errno_text(errno) +
                             "); the output folder must be a readable folder");
  while (::flock(lock->get(), LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK)
      throw std::runtime_error("output folder " + out_dir.string() +
                               " is in use: another 'gfobench run' holds it (a lock on the "
                               "folder); wait for that run to end, or give another --out");
    throw std::runtime_error(out_dir.string() + ": cannot be locked (" + errno_text(errno) + ")");
  }
  return lock;
}

// Appends `line` with one write(2) on a descriptor opened with O_APPEND, so that the line lands
// whole at the end of the file (a short write, which only a full disk causes, is completed).
void append_line(int fd, const std::string& line, const std::filesystem::path& path) {
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t count = ::write(fd, line.data() + written, line.size() - written);
    if (count < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(path.string() + ": cannot be written (" + errno_text(errno) + ")");
    }
    written += static_cast<std::size_t>(count);
  }
}

struct JournalContents {
  std::vector<Trial> trials;
  bool has_header = false;
};

// Reads an existing journal, checking its header against `header`. A damaged trial line (not
// JSON, not a trial, a trial that breaks results.json's rules, or a partial last line) is skipped
// with a warning, so that its trial runs again; a partial last line is cut off so that appends
// start on a fresh line.
JournalContents read_journal(const std::filesystem::path& path, const nlohmann::json& header,
                             const CampaignSpec& spec,
                             const std::function<void(const std::string&)>& warn) {
  JournalContents contents;
  if (!std::filesystem::exists(path)) return contents;
  const std::string text = read_file(path);
  std::size_t complete_length = 0;
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const auto end = text.find('\n', start);
    ++line_number;
    if (end == std::string::npos) {  // partial line: the writer died mid-line
      if (contents.has_header)
        warn(path.string() + ":" + std::to_string(line_number) +
             ": a partial last line (a run stopped while writing it); it is dropped and its "
             "trial runs again");
      break;
    }
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    complete_length = start;
    if (line.empty()) continue;
    nlohmann::json json;
    try {
      json = parse_json(line);
    } catch (const JsonParseError& error) {
      if (!contents.has_header)
        throw std::runtime_error(path.string() + ":" + std::to_string(line_number) +
                                 ": the header line is not valid JSON (" + error.what() +
                                 "); delete the journal to start over");
      warn(path.string() + ":" + std::to_string(line_number) +
           ": a damaged line (not valid JSON: " + error.what() +
           "); it is skipped and its trial runs again");
      continue;
    }
    if (!contents.has_header) {
      if (!json.is_object() || !json.contains("journal") || json.at("journal") != kJournalFormat ||
          !json.contains("campaign"))
        throw std::runtime_error(path.string() + ": the first line is not a " +
                                 std::string(kJournalFormat) +
                                 " header; expected a journal written by 'gfobench run'");
      if (json.at("campaign") != header.at("campaign"))
        throw std::runtime_error(path.string() + " belongs to another campaign (it differs in " +
                                 differences(json.at("campaign"), header.at("campaign")) +
                                 "); refusing to resume. Run with another --out, or delete " +
                                 path.parent_path().string() + " to start this campaign over");
      if (json.value("build", nlohmann::json()) != header.at("build"))
        throw std::runtime_error(
            path.string() + " was written by another build (it differs in " +
            differences(json.value("build", nlohmann::json::object()), header.at("build")) +
            "); refusing to mix builds in one result set. Run with another "
            "--out, or delete " +
            path.parent_path().string() + " to start this campaign over");
      contents.has_header = true;
      continue;
    }
    try {
      // The rules of results.json too: a line with a budget above the campaign's, more
      // evaluations than its budget or a rising trace is damaged, and its trial runs again.
      Trial trial = trial_from_json(json);
      check_trial_consistency(trial, spec);
      contents.trials.push_back(std::move(trial));
    } catch (const std::exception& error) {
      warn(path.string() + ":" + std::to_string(line_number) + ": a damaged line (" + error.what() +
           "); it is skipped and its trial runs again");
    }
  }
  if (complete_length < text.size()) {
    std::error_code error;
    std::filesystem::resize_file(path, complete_length, error);
    if (error)
      throw std::runtime_error(path.string() + ": cannot cut off its partial last line (" +
                               error.message() + ")");
  }
  return contents;
}

// OUT/machines.jsonl: one description per host that has run trials into OUT, each once, so
// that a campaign resumed elsewhere still describes every host its trials ran on. Appends the
// descriptions of `current` not in it yet; returns them all. A damaged line is skipped.
std::vector<nlohmann::json> record_machines(const std::filesystem::path& path,
                                            const std::vector<nlohmann::json>& current,
                                            const std::function<void(const std::string&)>& warn) {
  std::vector<nlohmann::json> machines;
  if (std::filesystem::exists(path)) {
    std::istringstream in(read_file(path));
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
      try {
        const auto machine = parse_json(line);
        if (!machine.is_object()) throw std::invalid_argument("not an object");
        machines.push_back(machine);
      } catch (const std::exception&) {
        warn(path.string() + ":" + std::to_string(number) +
             ": not a host description (a JSON object); it is skipped");
      }
    }
  }
  std::string added;
  for (const auto& machine : current) {
    if (std::find(machines.begin(), machines.end(), machine) != machines.end()) continue;
    added += machine.dump() + "\n";
    machines.push_back(machine);
  }
  if (!added.empty()) {
    const Descriptor file(::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644));
    if (file.get() < 0)
      throw std::runtime_error(path.string() + ": cannot be opened for appending (" +
                               errno_text(errno) + ")");
    append_line(file.get(), added, path);
  }
  return machines;
}

// OUT/conditions.jsonl: one conditions block (conditions.hpp) per line, appended as each
// closes, over every call of run into OUT. A damaged line is skipped: its block is lost, and
// the trials that name it are compared as trials without conditions.
Conditions read_conditions(const std::filesystem::path& path,
                           const std::function<void(const std::string&)>& warn) {
  Conditions conditions;
  if (!std::filesystem::exists(path)) return conditions;
  std::istringstream in(read_file(path));
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    try {
      ConditionsBlock block = conditions_block_from_json(parse_json(line));
      if (!conditions.blocks.empty() && block.index <= conditions.blocks.back().index)
        throw std::invalid_argument("out of order");
      conditions.blocks.push_back(std::move(block));
    } catch (const std::exception& error) {
      warn(path.string() + ":" + std::to_string(number) + ": not a conditions block (" +
           error.what() + "); it is skipped");
    }
  }
  return conditions;
}

Trial run_trial(const CampaignSpec& spec, const Problem& problem, const Solver& solver,
                std::size_t solver_index, std::uint64_t repetition) {
  const SolverEntry& entry = spec.solvers[solver_index];
  RunOptions run;
  run.budget = trial_budget(spec, problem.dimension());
  run.max_wall_seconds = spec.max_wall_seconds;
  run.record_points = spec.record_points;
  run.seed = trial_seed(spec.seed, problem.id, entry.label, repetition);
  const auto targets = spec.targets.find(problem.id);
  if (spec.stop_at_final_target && targets != spec.targets.end() && !targets->second.empty())
    run.target = targets->second.back();  // the smallest: the list is descending
  Trial trial;
  trial.run = solve(problem, solver, run);
  trial.label = entry.label;
  trial.solver_id = entry.id;
  trial.repetition = repetition;
  if (targets != spec.targets.end()) {
    const auto hits = evaluations_to_reach_each(trial.run.trace, targets->second);
    for (std::size_t t = 0; t < hits.size(); ++t)
      trial.evaluations_to_target.push_back({targets->second[t], hits[t]});
  }
  return trial;
}

// Refuses a campaign that would not fit the output folder's disk or the machine's memory (the
// footprint, before anything is written), passes on the footprint's warnings, and creates the
// folder.
void prepare_output_folder(const CampaignSpec& spec, const std::vector<std::size_t>& dimensions,
                           const std::filesystem::path& out_dir,
                           const std::function<void(const std::string&)>& warn) {
  const FootprintVerdict footprint =
      judge_footprint(estimate_footprint(spec, dimensions),
                      free_disk_bytes(out_dir).value_or(std::numeric_limits<double>::infinity()),
                      machine_memory_bytes().value_or(std::numeric_limits<double>::infinity()));
  if (footprint.refusal)
    throw std::invalid_argument("campaign '" + spec.name + "': " + *footprint.refusal);
  for (const auto& warning : footprint.warnings)
    warn("campaign '" + spec.name + "': " + warning);
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error)
    throw std::runtime_error(out_dir.string() + ": cannot be created (" + error.message() + ")");
}

// The journal's trials in the campaign's order, each at its index; a trial of another campaign
// (no index has its problem, label, repetition and seed) or a second copy is passed over.
std::vector<std::optional<Trial>> resume(const CampaignSpec& spec, std::vector<Trial> journal) {
  const std::size_t total = spec.trial_count();
  std::unordered_map<std::string, std::size_t> index_of;
  for (std::size_t i = 0; i < total; ++i) {
    const TrialKey key = trial_key(spec, i);
    const auto& problem = spec.problems[key.problem_index];
    const auto& label = spec.solvers[key.solver_index].label;
    const auto repetition = spec.repetitions[key.repetition_index];
    index_of[trial_identity(problem, label, repetition,
                            trial_seed(spec.seed, problem, label, repetition))] = i;
  }
  std::vector<std::optional<Trial>> done(total);
  for (auto& trial : journal) {
    const auto found = index_of.find(
        trial_identity(trial.problem(), trial.label, trial.repetition, trial.run.seed));
    if (found == index_of.end() || done[found->second]) continue;
    done[found->second] = std::move(trial);
  }
  return done;
}

// Starts measuring the machine's conditions: each block is appended to `path` and to
// `conditions` (under `mutex`: the monitor writes from its own thread), numbered after those of
// earlier calls.
void start_monitor(std::optional<ConditionsMonitor>& monitor, Conditions& conditions,
                   std::mutex& mutex, const std::filesystem::path& path) {
  const std::size_t first = conditions.empty() ? 0 : conditions.blocks.back().index + 1;
  const std::size_t run = conditions.empty() ? 0 : conditions.blocks.back().run + 1;
  monitor.emplace(first, run, [&conditions, &mutex, path](const ConditionsBlock& block) {
    const Descriptor file(::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644));
    if (file.get() >= 0) append_line(file.get(), to_json(block).dump() + "\n", path);
    std::lock_guard guard(mutex);
    conditions.blocks.push_back(block);
  });
}

// results.json (with this machine's description) and summary.csv, each written atomically.
void write_results(ResultSet& results, const std::filesystem::path& out_dir) {
  results.machine = machine_info();
  save_results_atomically(results, out_dir / "results.json");
  write_file_atomically(out_dir / "summary.csv", summary_csv(summarize(results)));
}

}  // namespace

const Problem& CurrentProblem::get(const CampaignSpec& spec, std::size_t problem_index) {
  if (!problem_ || index_ != problem_index) {
    problem_.reset();  // the one kept goes before the next is built
    problem_ = make_problem(spec.problems[problem_index]);
    index_ = problem_index;
  }
  return *problem_;
}

std::vector<std::unique_ptr<Solver>> build_checked_solvers(CampaignSpec& spec) {
  // Build everything first, and check every pair, so that a bad campaign fails before any trial.
  std::vector<std::size_t> dimensions;
  for (const auto& id : spec.problems)
    dimensions.push_back(outline_problem(id).dimension);
  std::vector<std::unique_ptr<Solver>> solvers;
  for (auto& entry : spec.solvers) {
    solvers.push_back(make_solver(entry.id, entry.options));
    entry.options = solvers.back()->options();
  }
  for (std::size_t p = 0; p < spec.problems.size(); ++p)
    for (std::size_t s = 0; s < solvers.size(); ++s)
      if (const auto refused = solvers[s]->precheck(dimensions[p]))
        throw std::invalid_argument("campaign '" + spec.name + "': solver '" +
                                    spec.solvers[s].label + "' cannot run on " + spec.problems[p] +
                                    ": " + *refused);
  if (spec.trial_count() == 0)
    throw std::invalid_argument("campaign '" + spec.name + "' has no trials");
  return solvers;
}

Trial run_trial(const CampaignSpec& spec, const Problem& problem, const Solver& solver,
                std::size_t trial_index) {
  const TrialKey key = trial_key(spec, trial_index);
  return run_trial(spec, problem, solver, key.solver_index, spec.repetitions[key.repetition_index]);
}

std::string trial_identity(const std::string& problem, const std::string& label,
                           std::uint64_t repetition, std::uint64_t seed) {
  return problem + '\n' + label + '\n' + std::to_string(repetition) + '\n' + std::to_string(seed);
}

CampaignRun run_campaign(CampaignSpec spec, const RunnerOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();

  std::vector<std::unique_ptr<Solver>> solvers = build_checked_solvers(spec);
  const unsigned jobs =
      options.jobs != 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  spec.jobs = jobs + static_cast<unsigned>(options.run_remote ? options.remote_slots : 0);

  CampaignRun outcome;
  outcome.total = spec.trial_count();
  std::vector<std::size_t> dimensions;  // per problem: the footprint's and the budgets'
  for (const auto& id : spec.problems)
    dimensions.push_back(outline_problem(id).dimension);
  const auto warn = [&](const std::string& warning) {
    outcome.warnings.push_back(warning);
    if (options.warning) options.warning(warning);
  };
  prepare_output_folder(spec, dimensions, options.out_dir, warn);
  const auto lock = lock_output_folder(options.out_dir);
  outcome.journal = options.out_dir / "journal.jsonl";
  const nlohmann::json header = journal_header(spec);
  JournalContents journal = read_journal(outcome.journal, header, spec, warn);
  std::vector<std::optional<Trial>> done = resume(spec, std::move(journal.trials));
  outcome.resumed = static_cast<std::size_t>(
      std::count_if(done.begin(), done.end(), [](const auto& trial) { return trial.has_value(); }));
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < outcome.total; ++i)
    if (!done[i]) pending.push_back(i);

  auto journal_file = std::make_unique<Descriptor>(
      ::open(outcome.journal.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644));
  if (journal_file->get() < 0)
    throw std::runtime_error(outcome.journal.string() + ": cannot be opened for appending (" +
                             errno_text(errno) + ")");
  if (!journal.has_header) append_line(journal_file->get(), header.dump() + "\n", outcome.journal);
  const std::string host = host_name();
  const std::vector<nlohmann::json> machines = record_machines(
      options.out_dir / "machines.jsonl",
      options.machines.empty() ? std::vector{host_description()} : options.machines, warn);

  // The machine's conditions while this call's trials run, appended to OUT/conditions.jsonl
  // block by block after those of earlier calls.
  const auto conditions_path = options.out_dir / "conditions.jsonl";
  std::mutex conditions_mutex;  // guards conditions, written from the monitor's thread
  Conditions conditions = read_conditions(conditions_path, warn);
  std::optional<ConditionsMonitor> monitor;
  if (options.measure_conditions && !pending.empty())
    start_monitor(monitor, conditions, conditions_mutex, conditions_path);

  // Progress estimates the time left from the budgets of the trials still to run, which grow
  // with the dimension under budget_per_dimension, rather than from their number.
  const auto budget_of = [&](std::size_t index) {
    return static_cast<double>(
        trial_budget(spec, dimensions[trial_key(spec, index).problem_index]));
  };
  double budget_done = 0.0, budget_left = 0.0;
  for (const std::size_t index : pending)
    budget_left += budget_of(index);

  std::mutex mutex;  // guards done, the journal, the counters and progress
  std::size_t finished = outcome.resumed;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopping{false};
  std::exception_ptr failure;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  if (options.progress)
    options.progress({finished, outcome.total, outcome.resumed, 0.0, nullptr, 0.0, budget_left});

  // remote_slot: nullopt for a thread of this process, else the slot handed to run_remote.
  auto worker = [&](std::optional<std::size_t> remote_slot) {
    CurrentProblem problem;  // one copy per thread
    try {
      while (!stopping.load() && !(options.stop != nullptr && options.stop->load())) {
        const std::size_t slot = next.fetch_add(1);
        if (slot >= pending.size()) break;
        const std::size_t index = pending[slot];
        const TrialKey key = trial_key(spec, index);
        const auto block = monitor ? std::optional(monitor->current_block()) : std::nullopt;
        Trial trial;
        if (remote_slot) {
          trial = options.run_remote(*remote_slot, index);
        } else {
          trial = run_trial(spec, problem.get(spec, key.problem_index), *solvers[key.solver_index],
                            key.solver_index, spec.repetitions[key.repetition_index]);
          trial.host = host;
          trial.rank = options.rank;
        }
        trial.block = block;
        const std::string line = to_json(trial).dump() + "\n";
        std::lock_guard guard(mutex);
        append_line(journal_file->get(), line, outcome.journal);
        done[index] = std::move(trial);
        ++finished;
        ++outcome.ran;
        budget_done += budget_of(index);
        budget_left -= budget_of(index);
        if (options.progress)
          options.progress({finished, outcome.total, outcome.resumed, elapsed(), &*done[index],
                            budget_done, budget_left});
        if (options.stop_after_trials != 0 && outcome.ran >= options.stop_after_trials)
          stopping = true;
      }
    } catch (...) {
      std::lock_guard guard(mutex);
      if (!failure) failure = std::current_exception();
      stopping = true;
    }
  };
  std::vector<std::thread> threads;
  const std::size_t thread_count =
      std::min<std::size_t>(jobs, std::max<std::size_t>(1, pending.size()));
  for (std::size_t t = 0; t < thread_count; ++t)
    threads.emplace_back(worker, std::nullopt);
  if (options.run_remote)
    for (std::size_t slot = 0; slot < std::min(options.remote_slots, pending.size()); ++slot)
      threads.emplace_back(worker, slot);
  for (auto& thread : threads)
    thread.join();
  journal_file.reset();
  monitor.reset();  // closes the last block
  if (failure) std::rethrow_exception(failure);

  outcome.results.campaign = spec;
  outcome.results.machines = machines;
  outcome.results.conditions = std::move(conditions);
  for (auto& trial : done)
    if (trial) outcome.results.trials.push_back(std::move(*trial));
  // A stop asked for while the last trials ran is honoured too: the results are not written.
  outcome.complete = outcome.results.trials.size() == outcome.total &&
                     !(options.stop != nullptr && options.stop->load());
  // A stop requested once the last trial is done still writes the results: the atomic writes
  // finish (they block SIGINT and SIGTERM while they run) or never start.
  if (outcome.complete) write_results(outcome.results, options.out_dir);
  return outcome;
}

double estimated_seconds_left(const ProgressUpdate& update) {
  if (!(update.budget_done > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return update.elapsed_seconds / update.budget_done * update.budget_left;
}

}  // namespace gfo::campaign
