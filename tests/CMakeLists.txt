include(GoogleTest)

# gfo_test(NAME [SERIAL] source... [LINK target...]): one test program, its tests discovered by
# ctest, linked with the problems and solvers and the LINK targets. SERIAL runs them alone, for
# tests that compare timings and would see the load of parallel tests.
function(gfo_test name)
  cmake_parse_arguments(PARSE_ARGV 1 GFO_TEST "SERIAL" "" "LINK")
  add_executable(${name} ${GFO_TEST_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE gfobench::problems gfobench::solvers ${GFO_TEST_LINK}
    GTest::gtest_main Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gfo_compile_options(${name})
  # The tests' own code at -O1 in a Release build: the code under test is the libraries', built
  # as they are; optimising the test files takes a third of their compile time (22 against 15 s
  # for report/compare_test.cpp) and changes no value (no fast-math, no contraction).
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  gfo_precompiled_headers(${name} test <gtest/gtest.h>)
  if(GFO_TEST_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# One folder per library, named after the library's folder, each with its own CMakeLists.txt
# listing its test programs: a test of solvers/ lives in tests/solvers/.
find_program(GFO_TEST_PYTHON3 NAMES python3 REQUIRED)
add_subdirectory(common)
add_subdirectory(problems)
add_subdirectory(solvers)
add_subdirectory(campaign)
add_subdirectory(report)
add_subdirectory(export)
add_subdirectory(cli)
add_subdirectory(studio)
add_subdirectory(python)
add_subdirectory(cost)

# Smoke runs of the benchmark programs (bench/), every benchmark once, so they cannot
# rot; Google Benchmark 1.7 takes the minimum time as plain seconds ("0.001s" came with 1.8).
if(TARGET problem_benchmark)
  add_test(NAME problem_benchmark_smoke COMMAND problem_benchmark --benchmark_min_time=0.001)
  # Without the three whose linear algebra grows as n^3 per step, whose one 40-D run takes
  # 10-70 s (BOBYQA, COBYLA, MLSL around BOBYQA); at 10-D they run.
  add_test(NAME solver_benchmark_smoke COMMAND solver_benchmark --benchmark_min_time=0.001
    "--benchmark_filter=-overhead/(nlopt-bobyqa|nlopt-cobyla|nlopt-mlsl-lds)/sphere-40")
endif()
if(TARGET campaign_benchmark)
  add_test(NAME campaign_benchmark_smoke COMMAND campaign_benchmark --benchmark_min_time=0.001)
endif()
# The package: install this build tree into a temporary prefix, build examples/user_project
# against it alone and run it (scripts/test-install.sh). It compiles the example, so it gets
# a generous timeout; it needs the whole build (the install takes every installed target).
# The pip test (python/) installs the same tree: one at a time, both write
# install_manifest.txt.
if(GFO_INSTALL AND TARGET gfobench)
  add_test(NAME install_and_use_package
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test-install.sh --no-build ${PROJECT_BINARY_DIR})
  set_tests_properties(install_and_use_package PROPERTIES TIMEOUT 1200 LABELS "install;slow"
    RESOURCE_LOCK gfo_install_tree)
endif()
