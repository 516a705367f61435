// Ctrl-C and SIGTERM while a campaign runs: the first asks the runner to start no new trial,
// a second leaves at once (the journal holds every finished trial), and once every trial is done
// any of them leaves at once too. Exits that way have status 130, as an interrupted run does.
#pragma once

#include <signal.h>

#include <atomic>

namespace gfo::cli {

// Installs the handling of SIGINT and SIGTERM on construction and puts back the handlers it
// replaced on destruction, however the scope is left. One scope at a time: the handler's state
// is the process's.
class InterruptScope {
 public:
  InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
  ~InterruptScope();

  // Set by the first signal: RunnerOptions::stop.
  const std::atomic<bool>* stop() const;
  // Every trial is done and what is left is writing the results: a signal now leaves at once,
  // since the journal holds every trial and the result files are written atomically.
  void writing_results() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace gfo::cli
