// studio: the teaching page's web server (studio/).
#include <csignal>
#include <iostream>
#include <memory>

#include <pthread.h>

#include <gfo/studio/server.hpp>
#include "cli/commands.hpp"

namespace gfo::cli {

namespace {

struct StudioArguments {
  gfo::studio::StudioOptions options;
  std::string web_root;
};

void run_studio(const StudioArguments& arguments) {
  gfo::studio::StudioOptions options = arguments.options;
  options.web_root = arguments.web_root;
  // Ctrl-C and SIGTERM are waited for by this thread, not delivered to the server's threads,
  // which start with them blocked.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::unique_ptr<gfo::studio::StudioServer> server;
  try {
    server = std::make_unique<gfo::studio::StudioServer>(options);
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  }
  if (const auto warning = gfo::studio::exposure_warning(options.host))
    std::cerr << *warning << std::endl;
  server->start();
  std::cout << "gfobench studio: open " << server->url() << " (Ctrl-C stops it)" << std::endl;
  int received = 0;
  sigwait(&signals, &received);
  std::cout << "gfobench studio: stopped" << std::endl;
  server->stop();
}

}  // namespace

void add_studio_command(CLI::App& app) {
  auto arguments = std::make_shared<StudioArguments>();
  auto* command = app.add_subcommand(
      "studio",
      "serve the teaching page: watch solvers search 2-D problems, reduce GOOD's "
      "intervals on the APR 20 robot (open the address it prints)");
  command->add_option("--port", arguments->options.port, "TCP port; 0 picks a free one")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  command
      ->add_option("--host", arguments->options.host,
                   "address to listen on (127.0.0.1: this machine only)")
      ->capture_default_str()
      ->check(kNotEmpty);
  command->add_option("--web-root", arguments->web_root,
                      "folder of the page's files (default: share/gfobench/studio beside the "
                      "program)");
  command
      ->add_option("--max-budget", arguments->options.limits.max_budget,
                   "evaluations a robot round may ask for")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  command
      ->add_option("--max-search-budget", arguments->options.limits.max_search_budget,
                   "evaluations a watched run may ask for (every point goes to the page)")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  command
      ->add_option("--max-seconds", arguments->options.limits.max_run_seconds,
                   "wall time of one run, in seconds")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  command->callback([arguments] { run_studio(*arguments); });
}

}  // namespace gfo::cli
