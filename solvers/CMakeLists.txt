add_library(gfo_solvers
  evaluator.cpp
  ga.cpp
  mc.cpp
  mc_reduce.cpp
  nlopt_solver.cpp
  random.cpp
  registry.cpp
  result_json.cpp
  solver.cpp
)
add_library(gfo::solvers ALIAS gfo_solvers)
target_link_libraries(gfo_solvers PUBLIC gfo::problems NLopt::nlopt nlohmann_json::nlohmann_json)
