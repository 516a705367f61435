add_executable(gfobench
  campaign_commands.cpp
  main.cpp
  problem_commands.cpp
  report_commands.cpp
  solver_commands.cpp
)
target_link_libraries(gfobench PRIVATE gfo::problems gfo::solvers gfo::campaign gfo::report
  gfo::text_table CLI11::CLI11 nlohmann_json::nlohmann_json)
