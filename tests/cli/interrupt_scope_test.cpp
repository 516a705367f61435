// The run command's signal handling: installed for the scope, the handlers it replaced put back
// on every way out of it, a first signal only asks to stop, and signals while the results are
// written leave at once with status 130.
#include <gtest/gtest.h>

#include <signal.h>

#include <stdexcept>

#include "cli/interrupt_scope.hpp"

namespace gfo::cli {
namespace {

volatile sig_atomic_t g_caught = 0;
extern "C" void catch_signal(int) {
  g_caught = 1;
}

using Handler = void (*)(int);

Handler current_handler(int signal) {
  struct sigaction now {};
  sigaction(signal, nullptr, &now);
  return now.sa_handler;
}

// Puts a handler of the test's own on SIGINT and SIGTERM for the test, and the old ones back.
class OwnHandlers : public ::testing::Test {
 protected:
  void SetUp() override {
    struct sigaction action {};
    action.sa_handler = catch_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
    g_caught = 0;
  }
  void TearDown() override {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

TEST_F(OwnHandlers, ScopeReplacesTheHandlersAndRestoresThem) {
  {
    const InterruptScope scope;
    EXPECT_NE(current_handler(SIGINT), &catch_signal);
    EXPECT_NE(current_handler(SIGTERM), &catch_signal);
  }
  EXPECT_EQ(current_handler(SIGINT), &catch_signal);
  EXPECT_EQ(current_handler(SIGTERM), &catch_signal);
}

TEST_F(OwnHandlers, ScopeLeftByAnExceptionRestoresTheHandlers) {
  EXPECT_THROW(
      {
        const InterruptScope scope;
        throw std::runtime_error("a trial failed");
      },
      std::runtime_error);
  EXPECT_EQ(current_handler(SIGINT), &catch_signal);
  EXPECT_EQ(current_handler(SIGTERM), &catch_signal);
}

TEST_F(OwnHandlers, FirstSignalAsksToStopAndIsNotPassedOn) {
  {
    const InterruptScope scope;
    EXPECT_FALSE(scope.stop()->load());
    raise(SIGINT);
    EXPECT_TRUE(scope.stop()->load());
  }
  EXPECT_EQ(g_caught, 0);
  {
    // A new scope starts without the last one's request.
    const InterruptScope scope;
    EXPECT_FALSE(scope.stop()->load());
  }
  raise(SIGTERM);
  EXPECT_EQ(g_caught, 1);
}

TEST(InterruptScopeDeathTest, SecondSignalLeavesWith130) {
  EXPECT_EXIT(
      {
        const InterruptScope scope;
        raise(SIGINT);
        raise(SIGTERM);
      },
      ::testing::ExitedWithCode(130), "stopped; rerun the same command to resume");
}

TEST(InterruptScopeDeathTest, SignalWhileWritingResultsLeavesWith130) {
  EXPECT_EXIT(
      {
        const InterruptScope scope;
        scope.writing_results();
        raise(SIGTERM);
      },
      ::testing::ExitedWithCode(130), "stopped while writing the results");
}

}  // namespace
}  // namespace gfo::cli
