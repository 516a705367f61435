#include "cli/interrupt_scope.hpp"

#include <unistd.h>

namespace gfo::cli {

namespace {

// A signal handler sees only globals; InterruptScope resets them on entry and on exit.
std::atomic<bool> g_interrupted{false};
// Set once every trial is done: what is left is writing the results.
std::atomic<bool> g_writing_results{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void on_interrupt(int) {
  if (g_writing_results.load()) {
    // The journal holds every trial. The atomic writes block this signal while they run, so
    // leaving now leaves each result file whole, either the new one or none (or the old one).
    constexpr char message[] =
        "\ngfobench: stopped while writing the results; every trial is in the journal: rerun "
        "the same command to write them\n";
    const ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
    (void)ignored;
    _exit(130);
  }
  if (g_interrupted.exchange(true)) {
    // Second Ctrl-C: leave now. The journal holds every finished trial already.
    constexpr char message[] = "\ngfobench: stopped; rerun the same command to resume\n";
    const ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
    (void)ignored;
    _exit(130);
  }
}

}  // namespace

InterruptScope::InterruptScope() {
  g_interrupted = false;
  g_writing_results = false;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  g_writing_results = false;
}

const std::atomic<bool>* InterruptScope::stop() const {
  return &g_interrupted;
}

void InterruptScope::writing_results() const {
  g_writing_results = true;
}

}  // namespace gfo::cli
