# The solver interface, the evaluator every solver evaluates through, the registry, the solvers.
gfo_library(solvers
  cmaes.cpp
  coordinate_search.cpp
  evaluator.cpp
  ga/archive.cpp
  ga/coding.cpp
  ga/frame.cpp
  ga/operators.cpp
  ga/options.cpp
  ga/restart.cpp
  ga/run.cpp
  geometric.cpp
  mc.cpp
  mc_reduce.cpp
  nlopt_methods.cpp
  nlopt_solver.cpp
  options.cpp
  random.cpp
  registry.cpp
  result_json.cpp
  solver.cpp
)
target_link_libraries(gfo_solvers PUBLIC gfo_problems NLopt::nlopt nlohmann_json::nlohmann_json)
target_link_libraries(gfo_solvers PRIVATE Eigen3::Eigen)
# The ga's internal headers (solvers/ga/*.hpp), included as "solvers/ga/x.hpp", as tests do.
target_include_directories(gfo_solvers PRIVATE ${PROJECT_SOURCE_DIR})
# Eigen's eigensolver, compiled for AVX-512 by GCC 12, draws false "may be used uninitialized"
# warnings from inside Eigen's packet kernels.
set_source_files_properties(cmaes.cpp ga/frame.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# pagmo2 (Debian's libpagmo-dev) in a target of its own: pagmo's headers hold Eigen objects laid
# out as in Debian's generic x86-64 build of libpagmo, so the one source that includes them is
# compiled without -march=native and without EIGEN_DONT_VECTORIZE (solvers/pagmo/adapter.hpp).
find_package(pagmo 2.18 REQUIRED CONFIG)
add_library(gfo_pagmo_adapter STATIC pagmo/adapter.cpp)
set_target_properties(gfo_pagmo_adapter PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(gfo_pagmo_adapter PRIVATE cxx_std_20)
# -march=x86-64 last, so that an instruction set given in CMAKE_CXX_FLAGS (as
# scripts/check-determinism.sh gives x86-64-v3) does not reach pagmo's headers either.
target_compile_options(gfo_pagmo_adapter PRIVATE -Wall -Wextra -ffp-contract=off -march=x86-64
  -mtune=generic)
# pagmo's library was built trusting glibc's malloc to align Eigen's storage (Eigen's default on
# x86-64); Eigen stops trusting it under AddressSanitizer, and then frees pagmo's matrices with
# its own aligned free. Say what the library assumed, so that both sides agree in every build.
target_compile_definitions(gfo_pagmo_adapter PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
target_include_directories(gfo_pagmo_adapter PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(gfo_pagmo_adapter PRIVATE Pagmo::pagmo)
target_sources(gfo_solvers PRIVATE pagmo_methods.cpp pagmo_solver.cpp)
target_link_libraries(gfo_solvers PRIVATE gfo_pagmo_adapter)
# Installed beside libgfo_solvers, which a static build links with it.
set_property(GLOBAL APPEND PROPERTY GFO_LIBRARIES gfo_pagmo_adapter)
