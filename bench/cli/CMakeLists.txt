add_executable(gfobench
  campaign_commands.cpp
  main.cpp
  problem_commands.cpp
  report_commands.cpp
  solver_commands.cpp
  table.cpp
)
target_link_libraries(gfobench PRIVATE gfo::problems gfo::solvers gfo::report CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(gfobench PRIVATE gfo::campaign)
