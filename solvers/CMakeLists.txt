add_library(gfo_solvers
  evaluator.cpp
  ga.cpp
  ga_frame.cpp
  geometric.cpp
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
target_link_libraries(gfo_solvers PRIVATE Eigen3::Eigen)
# Eigen's eigensolver, compiled for AVX-512 by GCC 12, draws false "may be used uninitialized"
# warnings from inside Eigen's packet kernels.
set_source_files_properties(ga_frame.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
