// The whole gfobench command line (list, describe, eval, solve, run, compare, report, history)
// as one call, so that a program of its own gets it with its own problems and solvers:
//
//   int main(int argc, char** argv) {
//     gfo::register_problem(...);   // gfo/problems/registry.hpp
//     gfo::register_solver(...);    // gfo/solvers/registry.hpp
//     return gfo::cli::run_command_line(argc, argv);
//   }
#pragma once

namespace gfo::cli {

// Parses the arguments and runs the subcommand. Returns the exit status: 0 on success, 2 for
// input the user must correct (printed on standard error), and what the subcommand documents
// otherwise (compare: 1 when something regressed).
int run_command_line(int argc, char** argv);

}  // namespace gfo::cli
