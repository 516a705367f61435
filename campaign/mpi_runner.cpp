#include <gfo/campaign/mpi_runner.hpp>
#include <gfo/common/json_number.hpp>

// MPI's C API alone: no C++ bindings (deprecated, and a library of their own to link).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include <gfo/campaign/machine.hpp>
#include <gfo/problems/registry.hpp>

namespace gfo::campaign::mpi {

namespace {

// Tags: a trial's index to a rank, and its trial back, carry the tag of the rank's slot
// (0 .. jobs - 1); the end of the campaign has a tag of its own.
constexpr int kEndTag = 32000;  // MPI guarantees tags up to 32767

// How long a waiting loop waits between polls of MPI: from kShortestPoll right after a message
// (the next one often follows), doubling while nothing comes, up to kLongestPoll. A poll (an
// MPI_Iprobe) costs microseconds, so polling at most 20000 times a second and mostly 1000 takes
// next to nothing from the trials, and a reply waits at most a millisecond. What a thread of
// this process hands over (a trial to send) wakes the loop at once.
constexpr auto kShortestPoll = std::chrono::microseconds(50);
constexpr auto kLongestPoll = std::chrono::microseconds(1000);

class PollInterval {
 public:
  void reset() { next_ = kShortestPoll; }
  std::chrono::microseconds next() {
    const auto interval = next_;
    next_ = std::min(next_ * 2, kLongestPoll);
    return interval;
  }

 private:
  std::chrono::microseconds next_ = kShortestPoll;
};

// What rank 0 sends with kEndTag: how the campaign ended.
constexpr const char* kEndComplete = "complete";
constexpr const char* kEndIncomplete = "incomplete";
constexpr const char* kEndFailed = "failed";

void check(int status, const char* call) {
  if (status == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(status, text, &length);
  throw std::runtime_error(std::string(call) + " failed: " + std::string(text, length));
}

void send_text(int rank, int tag, const std::string& text) {
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("a message of " + std::to_string(text.size()) +
                             " bytes is too long for MPI");
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, rank, tag, MPI_COMM_WORLD),
        "MPI_Send");
}

struct Message {
  int source = 0;
  int tag = 0;
  std::string text;
};

// The next message from `source` (or any), if one has arrived; never blocks.
std::optional<Message> poll(int source) {
  int arrived = 0;
  MPI_Status status;
  check(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
  if (arrived == 0) return std::nullopt;
  int count = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
  Message message{status.MPI_SOURCE, status.MPI_TAG,
                  std::string(static_cast<std::size_t>(count), '\0')};
  check(MPI_Recv(message.text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return message;
}

// Every rank's `text`, on rank 0 (empty elsewhere).
std::vector<std::string> gather(const Session& session, const std::string& text) {
  const int length = static_cast<int>(text.size());
  std::vector<int> lengths(static_cast<std::size_t>(session.size()));
  check(MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
        "MPI_Gather");
  std::vector<int> offsets(lengths.size(), 0);
  std::string all;
  if (session.rank() == 0) {
    for (std::size_t r = 1; r < lengths.size(); ++r)
      offsets[r] = offsets[r - 1] + lengths[r - 1];
    all.resize(static_cast<std::size_t>(offsets.back() + lengths.back()));
  }
  check(MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(),
                    MPI_CHAR, 0, MPI_COMM_WORLD),
        "MPI_Gatherv");
  std::vector<std::string> texts;
  if (session.rank() == 0)
    for (std::size_t r = 0; r < lengths.size(); ++r)
      texts.push_back(
          all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
  return texts;
}

// Rank 0's `text`, on every rank.
std::string broadcast(const Session& session, const std::string& text) {
  int length = static_cast<int>(text.size());
  check(MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::string result =
      session.rank() == 0 ? text : std::string(static_cast<std::size_t>(length), '\0');
  check(MPI_Bcast(result.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return result;
}

// What must be equal on every rank for their trials to be one result set.
std::string campaign_and_build(const CampaignSpec& spec) {
  return nlohmann::json{{"campaign", identity_json(spec)},
                        {"executable_fingerprint", executable_fingerprint()}}
      .dump();
}

unsigned thread_count(unsigned jobs) {
  return jobs != 0 ? jobs : std::max(1u, std::thread::hardware_concurrency());
}

// Rank 0: run_campaign, with the other ranks' threads as remote slots.
CampaignRun lead(const Session& session, CampaignSpec spec, const RunnerOptions& options,
                 const std::vector<std::string>& rank_info) {
  struct Slot {
    int rank = 0;
    int tag = 0;
    std::optional<std::string> reply;
  };
  std::vector<Slot> slots;
  std::map<std::pair<int, int>, std::size_t> slot_of;  // (rank, tag) -> slot
  RunnerOptions lead_options = options;
  lead_options.rank = 0;
  lead_options.machines.clear();
  std::vector<std::string> hosts;
  for (int rank = 0; rank < session.size(); ++rank) {
    const auto info = nlohmann::json::parse(rank_info[static_cast<std::size_t>(rank)]);
    hosts.push_back(info.at("machine").at("host").get<std::string>());
    if (std::find(lead_options.machines.begin(), lead_options.machines.end(), info.at("machine")) ==
        lead_options.machines.end())
      lead_options.machines.push_back(info.at("machine"));
    if (rank == 0) continue;
    const unsigned jobs = whole_number<unsigned>(info.at("jobs"), "jobs");
    for (unsigned tag = 0; tag < jobs; ++tag) {
      slot_of[{rank, static_cast<int>(tag)}] = slots.size();
      slots.push_back({rank, static_cast<int>(tag), std::nullopt});
    }
  }

  std::map<std::string, std::size_t> index_of;  // trial identity -> index, to check replies
  std::mutex mutex;                             // guards slots' replies and `outgoing`
  std::condition_variable replied;
  std::condition_variable handed_over;  // wakes the MPI loop: a trial to send, or the end
  std::deque<std::pair<std::size_t, std::size_t>> outgoing;  // (slot, trial index) to send
  lead_options.remote_slots = slots.size();
  lead_options.run_remote = [&](std::size_t slot, std::size_t index) {
    std::unique_lock lock(mutex);
    outgoing.emplace_back(slot, index);
    handed_over.notify_one();
    replied.wait(lock, [&] { return slots[slot].reply.has_value(); });
    const std::string reply = std::move(*slots[slot].reply);
    slots[slot].reply.reset();
    lock.unlock();
    const std::string where = "rank " + std::to_string(slots[slot].rank) + " (host " +
                              hosts[static_cast<std::size_t>(slots[slot].rank)] + ")";
    if (reply.empty() || reply[0] != 'T')
      throw std::runtime_error(where + ": trial " + std::to_string(index) + " failed: " +
                               (reply.empty() ? std::string("no reply") : reply.substr(1)));
    Trial trial = trial_from_json(nlohmann::json::parse(reply.substr(1)));
    const TrialKey key = trial_key(spec, index);
    const auto& problem = spec.problems[key.problem_index];
    const auto& label = spec.solvers[key.solver_index].label;
    const auto repetition = spec.repetitions[key.repetition_index];
    if (trial.problem() != problem || trial.label != label || trial.repetition != repetition ||
        trial.run.seed != trial_seed(spec.seed, problem, label, repetition))
      throw std::runtime_error(where + " sent back another trial than " + label + " on " + problem +
                               ", repetition " + std::to_string(repetition));
    return trial;
  };

  std::atomic<bool> finished{false};
  CampaignRun outcome;
  std::exception_ptr failure;
  std::thread campaign([&] {
    try {
      outcome = run_campaign(spec, lead_options);
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard guard(mutex);
    finished = true;
    handed_over.notify_one();
  });
  try {
    PollInterval interval;
    while (!finished.load()) {
      std::deque<std::pair<std::size_t, std::size_t>> to_send;
      {
        std::lock_guard guard(mutex);
        to_send.swap(outgoing);
      }
      for (const auto& [slot, index] : to_send)
        send_text(slots[slot].rank, slots[slot].tag, std::to_string(index));
      bool any = false;
      while (auto message = poll(MPI_ANY_SOURCE)) {
        any = true;
        const auto found = slot_of.find({message->source, message->tag});
        if (found == slot_of.end()) continue;  // no such slot: nothing waits for it
        std::lock_guard guard(mutex);
        slots[found->second].reply = std::move(message->text);
        replied.notify_all();
      }
      if (any || !to_send.empty()) {
        interval.reset();
        continue;
      }
      std::unique_lock lock(mutex);
      handed_over.wait_for(lock, interval.next(),
                           [&] { return !outgoing.empty() || finished.load(); });
    }
  } catch (...) {
    // MPI itself failed: nothing more can be sent or received; end the job.
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  campaign.join();
  const char* end = failure ? kEndFailed : outcome.complete ? kEndComplete : kEndIncomplete;
  for (int rank = 1; rank < session.size(); ++rank)
    send_text(rank, kEndTag, end);
  if (failure) std::rethrow_exception(failure);
  return outcome;
}

// Ranks 1 ..: run the trials rank 0 sends until it says the campaign ended.
CampaignRun follow(CampaignSpec spec, const std::vector<std::unique_ptr<Solver>>& solvers,
                   unsigned jobs, int rank) {
  std::mutex mutex;
  std::condition_variable work;
  std::condition_variable handed_over;             // wakes the MPI loop: a trial to send back
  std::deque<std::pair<int, std::size_t>> queue;   // (tag, trial index)
  std::deque<std::pair<int, std::string>> outbox;  // (tag, reply)
  bool closing = false;
  const std::string host = host_name();
  auto worker = [&] {
    CurrentProblem problem;
    for (;;) {
      std::unique_lock lock(mutex);
      work.wait(lock, [&] { return closing || !queue.empty(); });
      if (queue.empty()) return;
      const auto [tag, index] = queue.front();
      queue.pop_front();
      lock.unlock();
      std::string reply;
      try {
        const TrialKey key = trial_key(spec, index);
        Trial trial = run_trial(spec, problem.get(spec, key.problem_index),
                                *solvers[key.solver_index], index);
        trial.host = host;
        trial.rank = rank;
        reply = "T";
        reply += to_json(trial).dump();
      } catch (const std::exception& error) {
        reply = "E";
        reply += error.what();
      }
      lock.lock();
      outbox.emplace_back(tag, std::move(reply));
      handed_over.notify_one();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < jobs; ++t)
    threads.emplace_back(worker);
  std::string end;
  try {
    PollInterval interval;
    while (end.empty()) {
      bool any = false;
      while (auto message = poll(0)) {
        any = true;
        if (message->tag == kEndTag) {
          end = message->text;
          break;
        }
        const std::size_t index = std::stoull(message->text);
        if (index >= spec.trial_count())
          throw std::runtime_error("rank 0 sent trial " + message->text + " of " +
                                   std::to_string(spec.trial_count()));
        std::lock_guard guard(mutex);
        queue.emplace_back(message->tag, index);
        work.notify_one();
      }
      std::deque<std::pair<int, std::string>> to_send;
      {
        std::lock_guard guard(mutex);
        to_send.swap(outbox);
      }
      for (const auto& [tag, reply] : to_send)
        send_text(0, tag, reply);
      if (any || !to_send.empty()) {
        interval.reset();  // a trial sent back: its successor comes soon
        continue;
      }
      std::unique_lock lock(mutex);
      handed_over.wait_for(lock, interval.next(), [&] { return !outbox.empty(); });
    }
  } catch (...) {
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  {
    std::lock_guard guard(mutex);
    closing = true;
  }
  work.notify_all();
  for (auto& thread : threads)
    thread.join();
  if (end == kEndFailed) throw FailedElsewhere("the campaign failed on rank 0");
  CampaignRun outcome;
  outcome.total = spec.trial_count();
  outcome.complete = end == kEndComplete;
  return outcome;
}

}  // namespace

bool launched_by_mpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(variable) != nullptr) return true;
  return false;
}

Session::Session() {
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  MPI_Finalize();
}

std::optional<std::string> first_error(const Session& session,
                                       const std::optional<std::string>& error) {
  const int mine = error ? session.rank() : session.size();
  int first = session.size();
  check(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
  if (first == session.size()) return std::nullopt;
  std::string text;
  if (session.rank() == first)
    text = first == 0 ? *error
                      : "rank " + std::to_string(first) + " (host " + host_name() + "): " + *error;
  int length = static_cast<int>(text.size());
  check(MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD), "MPI_Bcast");
  text.resize(static_cast<std::size_t>(length));
  check(MPI_Bcast(text.data(), length, MPI_CHAR, first, MPI_COMM_WORLD), "MPI_Bcast");
  return text;
}

CampaignRun run_campaign_mpi(const Session& session, CampaignSpec spec,
                             const RunnerOptions& options) {
  std::optional<std::string> error;
  std::vector<std::unique_ptr<Solver>> solvers;
  CampaignSpec checked = spec;
  try {
    solvers = build_checked_solvers(checked);
  } catch (const std::exception& failure) {
    error = failure.what();
  }
  const std::string mine = campaign_and_build(spec);
  const std::string leaders = broadcast(session, mine);
  if (!error && mine != leaders)
    error =
        "this rank reads another campaign or runs another gfobench build than rank 0 (give "
        "every rank the same campaign file and the same gfobench program)";
  if (const auto first = first_error(session, error)) {
    if (session.rank() == 0) throw std::invalid_argument(*first);
    throw FailedElsewhere(*first);
  }
  const unsigned jobs = thread_count(options.jobs);
  const auto rank_info =
      gather(session, nlohmann::json{{"jobs", jobs}, {"machine", host_description()}}.dump());
  if (session.size() == 1) {  // nothing to hand out: run_campaign alone, as without MPI
    RunnerOptions alone = options;
    alone.rank = 0;
    alone.machines = {nlohmann::json::parse(rank_info.front()).at("machine")};
    return run_campaign(std::move(spec), alone);
  }
  if (session.rank() == 0) return lead(session, std::move(spec), options, rank_info);
  return follow(std::move(checked), solvers, jobs, session.rank());
}

}  // namespace gfo::campaign::mpi
