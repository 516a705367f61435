cmake_minimum_required(VERSION 3.25)
project(gfobench VERSION 0.1.0 LANGUAGES CXX)

# gfobench as a library: one target per top-level folder (common, problems, solvers, campaign,
# report, export, studio, cli), public headers under include/gfo/, and gfobench::gfobench
# linking them all.
# Tests, benchmarks and the program are built when gfobench is the top-level project.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GFO_NATIVE "Compile gfobench's own targets for the host CPU (-march=native)" ON)
option(GFO_BUILD_PROGRAM "Build the gfobench program" ${PROJECT_IS_TOP_LEVEL})
option(GFO_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(GFO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(GFO_INSTALL "Generate the install rules and the package config" ${PROJECT_IS_TOP_LEVEL})
option(GFO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(GFO_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
option(GFO_BUILD_PYTHON "Build the gfobench Python module (when pybind11 and Python 3 are found)"
  ${PROJECT_IS_TOP_LEVEL})

find_package(NLopt 2.7 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(Threads REQUIRED)

# Scale-out over MPI (gfobench run under mpirun or srun; campaign/mpi_runner.cpp), built when
# MPI's C API is found; without it gfobench runs campaigns in one process.
option(GFO_WITH_MPI "Run campaigns across MPI ranks when an MPI implementation is found" ON)
set(GFO_MPI OFF)
if(GFO_WITH_MPI)
  enable_language(C)  # FindMPI checks its C API with the C compiler
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(GFO_MPI ON)
  endif()
endif()
message(STATUS "gfobench: MPI scale-out ${GFO_MPI}")

include(cmake/gfo_library.cmake)

add_subdirectory(common)
add_subdirectory(problems)
add_subdirectory(solvers)
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(export)
add_subdirectory(studio)
add_subdirectory(cli)
# The problem families that bring more than their problems keep all of it in their folder: each
# adds its files to the target of the layer they belong to (problem, report section, studio
# lesson), so the layers depend on each other as before.
add_subdirectory(problems/bbob)
add_subdirectory(problems/robot_apr20)

# Everything at once: what an outside project links.
add_library(gfo_gfobench INTERFACE)
add_library(gfobench::gfobench ALIAS gfo_gfobench)
set_target_properties(gfo_gfobench PROPERTIES EXPORT_NAME gfobench)
target_link_libraries(gfo_gfobench INTERFACE gfo_common gfo_problems gfo_solvers gfo_campaign
  gfo_report gfo_export gfo_studio gfo_cli)

if(GFO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(GFO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(GFO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GFO_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(GFO_INSTALL)
  include(cmake/gfo_install.cmake)
endif()
