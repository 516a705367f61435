// gfobench: problems, solvers and campaigns for gradient-free global optimisation.
#include <gfo/cli/command_line.hpp>

int main(int argc, char** argv) {
  return gfo::cli::run_command_line(argc, argv);
}
