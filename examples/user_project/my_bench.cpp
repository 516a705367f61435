// gfobench's command line with this project's problem, solver, report section and export
// format among the built-in ones:
//   my_bench list solvers
//   my_bench solve --problem my-problem --solver my-solver --budget 2000 --seed 1
//   my_bench run my_campaign.toml --out out/my
//   my_bench report out/my                      (with a "Near the optimum" table per problem)
//   my_bench export out/my --format hitting-times --out out/my/csv
#include <gfo/cli/command_line.hpp>

#include "my_extensions.hpp"

int main(int argc, char** argv) {
  my::register_my_problem();
  my::register_my_solver();
  my::register_my_report_section();
  my::register_my_export_format();
  return gfo::cli::run_command_line(argc, argv);
}
