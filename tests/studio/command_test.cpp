// `gfobench studio` as a user runs it: it prints its address, answers there, and stops on
// SIGTERM with status 0; a port it cannot have is refused with status 2.
#include <httplib.h>

#include <gtest/gtest.h>

#include <string>

#include <gfo/studio/server.hpp>

#include "tests/run_program.hpp"

namespace {

using gfo::testing::TemporaryDirectory;

TEST(StudioCommand, ServesUntilSigterm) {
  const TemporaryDirectory dir("studio-command");
  const pid_t pid =
      gfo::testing::start_program(GFOBENCH_BINARY, {"studio", "--port", "0"}, dir.path);
  std::string out;
  // The address line, waited for (a hang ends the test after a minute, not the suite).
  for (int i = 0; i < 6000 && out.find('\n') == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    out = gfo::testing::file_text(dir.path / "stdout.txt");
  }
  const auto at = out.find("http://127.0.0.1:");
  if (at == std::string::npos) kill(pid, SIGKILL);
  ASSERT_NE(at, std::string::npos) << out;
  const int port = std::stoi(out.substr(at + 17));
  httplib::Client client("127.0.0.1", port);
  const auto limits = client.Get("/api/limits");
  ASSERT_TRUE(limits);
  EXPECT_EQ(limits->status, 200);
  EXPECT_NE(limits->body.find("\"max_budget\":100000"), std::string::npos) << limits->body;
  kill(pid, SIGTERM);
  const auto run = gfo::testing::finish_program(pid, dir.path, std::chrono::seconds(60));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("stopped"), std::string::npos) << run.out;
}

TEST(StudioCommand, RefusesAPortItCannotHave) {
  const TemporaryDirectory dir("studio-port");
  const auto refused =
      gfo::testing::run_program(GFOBENCH_BINARY, {"studio", "--port", "70000"}, dir.path);
  EXPECT_EQ(refused.status, 2) << refused.err;
  // A port already bound: this test's own server's.
  httplib::Server holder;
  const int port = holder.bind_to_any_port("127.0.0.1");
  ASSERT_GT(port, 0);
  const auto busy = gfo::testing::run_program(GFOBENCH_BINARY,
                                              {"studio", "--port", std::to_string(port)}, dir.path);
  EXPECT_EQ(busy.status, 2) << busy.err;
  EXPECT_NE(busy.err.find("cannot listen on 127.0.0.1:" + std::to_string(port)), std::string::npos)
      << busy.err;
}

// Any address but a loopback one is warned about: whoever reaches it may run jobs here.
TEST(StudioCommand, WarnsOfAnAddressOthersCanReach) {
  for (const char* host : {"0.0.0.0", "::", "192.168.1.5", "example.org"}) {
    const auto warning = gfo::studio::exposure_warning(host);
    ASSERT_TRUE(warning.has_value()) << host;
    EXPECT_NE(warning->find("anyone who can connect to this port can run jobs"), std::string::npos);
  }
  for (const char* host : {"127.0.0.1", "127.0.0.2", "localhost", "::1"})
    EXPECT_FALSE(gfo::studio::exposure_warning(host).has_value()) << host;
}

}  // namespace
