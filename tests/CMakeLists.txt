include(GoogleTest)

# gfo_test(NAME source... ) : one test program per source file group, discovered by ctest.
function(gfo_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gfo::problems gfo::solvers GTest::gtest_main Threads::Threads ${GFO_TEST_LIBRARIES})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# One line per test file; tests/ mirrors the source tree by name.
gfo_test(test_report_mann_whitney bench/report/mann_whitney_test.cpp)
target_link_libraries(test_report_mann_whitney PRIVATE gfo::report)
gfo_test(test_classic problems/classic_test.cpp)
gfo_test(test_nlopt solvers/nlopt_solver_test.cpp)
