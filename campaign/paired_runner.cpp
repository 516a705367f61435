#include <gfo/campaign/paired_runner.hpp>

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <istream>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <thread>

#include <gfo/campaign/machine.hpp>
#include <gfo/campaign/runner.hpp>
#include <gfo/common/json_parse.hpp>

namespace gfo::campaign {

namespace {

// The cores this process may run on, in order.
std::vector<int> usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cores;
  if (::sched_getaffinity(0, sizeof set, &set) == 0)
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
      if (CPU_ISSET(cpu, &set)) cores.push_back(cpu);
  if (cores.empty()) cores.push_back(0);
  return cores;
}

// One worker process, talked to through two pipes.
class Worker {
 public:
  Worker(const std::filesystem::path& program, const std::string& campaign_file, int core)
      : program_(program.string()) {
    int to_child[2], from_child[2];
    if (::pipe2(to_child, O_CLOEXEC) != 0 || ::pipe2(from_child, O_CLOEXEC) != 0)
      throw std::runtime_error("compare-builds: cannot create pipes (" +
                               std::string(std::strerror(errno)) + ")");
    std::vector<std::string> arguments = {program_, "trial-worker"};
    if (!campaign_file.empty()) arguments.push_back(campaign_file);
    std::vector<char*> argv;
    for (auto& argument : arguments)
      argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ < 0)
      throw std::runtime_error("compare-builds: cannot start " + program_ + " (" +
                               std::string(std::strerror(errno)) + ")");
    if (pid_ == 0) {
      // Only async-signal-safe calls between fork and exec.
      ::dup2(to_child[0], STDIN_FILENO);
      ::dup2(from_child[1], STDOUT_FILENO);
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(core, &set);
      ::sched_setaffinity(0, sizeof set, &set);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(to_child[0]);
    ::close(from_child[1]);
    in_ = ::fdopen(to_child[1], "w");
    out_ = ::fdopen(from_child[0], "r");
    header_ = read_json("its first line");
  }
  ~Worker() {
    if (in_ != nullptr) std::fclose(in_);  // end of input: the worker returns
    if (out_ != nullptr) std::fclose(out_);
    int status = 0;
    if (pid_ > 0) ::waitpid(pid_, &status, 0);
  }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  const nlohmann::json& header() const { return header_; }
  const std::string& program() const { return program_; }

  Trial run(std::size_t index) {
    std::fprintf(in_, "%zu\n", index);
    std::fflush(in_);
    const nlohmann::json answer = read_json("trial " + std::to_string(index));
    if (answer.contains("error"))
      throw std::runtime_error(program_ + ": trial " + std::to_string(index) + ": " +
                               answer.at("error").dump());
    try {
      return trial_from_json(answer);
    } catch (const std::exception& error) {
      throw std::runtime_error(program_ + ": trial " + std::to_string(index) + ": not a trial (" +
                               error.what() + ")");
    }
  }

 private:
  nlohmann::json read_json(const std::string& what) {
    char* line = nullptr;
    std::size_t capacity = 0;
    const ssize_t length = ::getline(&line, &capacity, out_);
    const std::unique_ptr<char, decltype(&std::free)> owned(line, &std::free);
    if (length <= 0)
      throw std::runtime_error(program_ + " trial-worker ended before " + what +
                               " (is it a gfobench with the trial-worker command?)");
    try {
      return parse_json(std::string_view(line, static_cast<std::size_t>(length)));
    } catch (const JsonParseError& error) {
      throw std::runtime_error(program_ + ": " + what + " is not JSON (" + error.what() + ")");
    }
  }

  std::string program_;
  pid_t pid_ = -1;
  std::FILE* in_ = nullptr;
  std::FILE* out_ = nullptr;
  nlohmann::json header_;
};

}  // namespace

void run_trial_worker(CampaignSpec spec, std::istream& in, std::ostream& out) {
  const auto solvers = build_checked_solvers(spec);
  out << nlohmann::json{{"machine", machine_info()}, {"campaign", identity_json(spec)}}.dump()
      << std::endl;
  CurrentProblem problem;
  const std::size_t total = spec.trial_count();
  for (std::string line; std::getline(in, line);) {
    try {
      const std::size_t index = std::stoull(line);
      if (index >= total) throw std::out_of_range("beyond the campaign's trials");
      const TrialKey key = trial_key(spec, index);
      const Trial trial =
          run_trial(spec, problem.get(spec, key.problem_index), *solvers[key.solver_index], index);
      out << to_json(trial).dump() << std::endl;
    } catch (const std::exception& error) {
      out << nlohmann::json{{"error", "'" + line + "': " + error.what()}}.dump() << std::endl;
    }
  }
}

PairedRun run_paired(const CampaignSpec& spec, const PairedRunOptions& options) {
  // A worker writing to a pipe whose reader is gone must fail with EPIPE, not kill us.
  ::signal(SIGPIPE, SIG_IGN);
  const std::vector<int> cores = usable_cores();
  const unsigned jobs = options.jobs != 0 ? options.jobs : static_cast<unsigned>(cores.size());
  const std::size_t total = spec.trial_count();
  PairedRun run;
  std::vector<std::optional<Trial>> old_trials(total), new_trials(total);
  run.old_first.assign(total, true);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopping{false};
  std::mutex mutex;
  std::exception_ptr failure;
  std::size_t done = 0;
  nlohmann::json old_machine, new_machine;

  auto slot = [&](unsigned k) {
    try {
      const int core = cores[k % cores.size()];
      Worker old_worker(options.old_program, options.campaign_file, core);
      Worker new_worker(options.new_program, options.campaign_file, core);
      if (old_worker.header().value("campaign", nlohmann::json()) !=
          new_worker.header().value("campaign", nlohmann::json()))
        throw std::runtime_error("compare-builds: " + old_worker.program() + " and " +
                                 new_worker.program() +
                                 " read the campaign differently (other solvers, options or "
                                 "defaults); compare builds on a campaign both run alike");
      {
        std::lock_guard lock(mutex);
        old_machine = old_worker.header().value("machine", nlohmann::json::object());
        new_machine = new_worker.header().value("machine", nlohmann::json::object());
      }
      for (std::size_t turn = 0; !stopping.load(); ++turn) {
        const std::size_t index = next.fetch_add(1);
        if (index >= total) break;
        const bool old_first = turn % 2 == 0;
        std::optional<Trial> first, second;
        if (old_first) {
          first = old_worker.run(index);
          second = new_worker.run(index);
        } else {
          second = new_worker.run(index);
          first = old_worker.run(index);
        }
        std::lock_guard lock(mutex);
        old_trials[index] = std::move(first);
        new_trials[index] = std::move(second);
        run.old_first[index] = old_first;
        ++done;
        if (options.progress) options.progress(done, total);
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      stopping = true;
    }
  };
  std::vector<std::thread> threads;
  for (unsigned k = 0; k < std::max(1u, jobs); ++k)
    threads.emplace_back(slot, k);
  for (auto& thread : threads)
    thread.join();
  if (failure) std::rethrow_exception(failure);

  for (ResultSet* set : {&run.old_results, &run.new_results}) {
    set->campaign = spec;
    set->campaign.jobs = std::max(1u, jobs);
  }
  run.old_results.machine = old_machine;
  run.new_results.machine = new_machine;
  for (std::size_t i = 0; i < total; ++i) {
    run.old_results.trials.push_back(std::move(*old_trials[i]));
    run.new_results.trials.push_back(std::move(*new_trials[i]));
  }
  return run;
}

}  // namespace gfo::campaign
