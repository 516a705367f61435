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
# Smoke runs of the benchmark programs (bench/benchmarks), every benchmark once, so they cannot
# rot; Google Benchmark 1.7 takes the minimum time as plain seconds ("0.001s" came with 1.8).
if(TARGET problem_benchmark)
  add_test(NAME problem_benchmark_smoke COMMAND problem_benchmark --benchmark_min_time=0.001)
  add_test(NAME solver_benchmark_smoke COMMAND solver_benchmark --benchmark_min_time=0.001)
endif()
gfo_test(test_campaign bench/campaign/campaign_file_test.cpp bench/campaign/results_test.cpp bench/campaign/runner_test.cpp bench/campaign/statistics_test.cpp)
target_link_libraries(test_campaign PRIVATE gfo::campaign)
target_compile_definitions(test_campaign PRIVATE GFOBENCH_BINARY="$<TARGET_FILE:gfobench>")
add_dependencies(test_campaign gfobench)
gfo_test(test_report_compare bench/report/compare_test.cpp)
target_link_libraries(test_report_compare PRIVATE gfo::report)
target_compile_definitions(test_report_compare PRIVATE GFOBENCH_PATH="$<TARGET_FILE:gfobench>")
add_dependencies(test_report_compare gfobench)
gfo_test(test_report_html bench/report/html_report_test.cpp)
target_link_libraries(test_report_html PRIVATE gfo::report)
gfo_test(test_report_robot_config bench/report/robot_config_test.cpp)
target_link_libraries(test_report_robot_config PRIVATE gfo::report)
gfo_test(test_report_history bench/report/history_test.cpp)
target_link_libraries(test_report_history PRIVATE gfo::report)
