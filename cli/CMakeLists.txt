# The command line: a library (gfo::cli::run_command_line, for programs that register their own
# problems and solvers) and the gfobench program, which is nothing but a call to it.
gfo_library(cli
  campaign_commands.cpp
  command_line.cpp
  compare_builds_command.cpp
  export_commands.cpp
  interrupt_scope.cpp
  problem_commands.cpp
  report_commands.cpp
  solver_commands.cpp
  studio_command.cpp
)
target_link_libraries(gfo_cli PUBLIC gfo_campaign gfo_report gfo_export)
target_link_libraries(gfo_cli PRIVATE gfo_problems gfo_solvers gfo_common gfo_studio CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_include_directories(gfo_cli PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)

if(GFO_BUILD_PROGRAM OR GFO_BUILD_TESTS)
  add_executable(gfobench main.cpp)
  target_link_libraries(gfobench PRIVATE gfo_cli)
  gfo_compile_options(gfobench)
endif()
