cmake_minimum_required(VERSION 3.25)
project(gfobench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GFO_NATIVE "Compile for the host CPU (-march=native); results are reproducible per binary" ON)
option(GFO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GFO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GFO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

find_package(NLopt 2.7 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(Threads REQUIRED)

# Flags shared by every gfobench target. -fno-math-errno lets sqrt vectorise; it changes no
# value, only that errno is not set.
add_library(gfo_flags INTERFACE)
target_include_directories(gfo_flags INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_options(gfo_flags INTERFACE -Wall -Wextra -Wpedantic -fopenmp-simd -fno-math-errno)
if(GFO_NATIVE)
  target_compile_options(gfo_flags INTERFACE -march=native)
endif()
if(GFO_WARNINGS_AS_ERRORS)
  target_compile_options(gfo_flags INTERFACE -Werror)
endif()

add_subdirectory(problems)
add_subdirectory(solvers)
add_subdirectory(bench)

if(GFO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
