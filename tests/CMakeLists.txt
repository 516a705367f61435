include(GoogleTest)

# gfo_test(NAME [SERIAL] source...): one test program, its tests discovered by ctest. SERIAL
# runs them alone, for tests that compare timings and would see the load of parallel tests.
function(gfo_test name)
  cmake_parse_arguments(PARSE_ARGV 1 GFO_TEST "SERIAL" "" "")
  add_executable(${name} ${GFO_TEST_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE gfobench::problems gfobench::solvers GTest::gtest_main
    Threads::Threads)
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

# One line per test file; tests/ mirrors the source tree by name.
gfo_test(test_robot_apr20 problems/robot_apr20_test.cpp problems/robot_apr20_virtual_work.cpp
  problems/robot_apr20_virtual_work_test.cpp)
target_link_libraries(test_robot_apr20 PRIVATE Eigen3::Eigen)
gfo_test(test_nlopt solvers/nlopt_solver_test.cpp)
gfo_test(test_problem_registry problems/registry_test.cpp common/parameters_test.cpp)
gfo_test(test_common common/files_test.cpp common/format_test.cpp common/hash_test.cpp
  common/json_parse_test.cpp)
target_link_libraries(test_common PRIVATE nlohmann_json::nlohmann_json)
gfo_test(test_evaluator solvers/evaluator_test.cpp)
gfo_test(test_solver_contract solvers/solver_contract_test.cpp)
gfo_test(test_report_mann_whitney report/mann_whitney_test.cpp)
target_link_libraries(test_report_mann_whitney PRIVATE gfobench::report)
gfo_test(test_classic problems/classic_test.cpp)
# COCO's and IOHexperimenter's values for BBOB, committed with their provenance (README.md there).
set(GFO_BBOB_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data/bbob")
gfo_test(test_bbob problems/bbob_test.cpp)
target_compile_definitions(test_bbob PRIVATE GFO_BBOB_DATA_DIR="${GFO_BBOB_DATA_DIR}")
gfo_test(test_report_compare SERIAL report/compare_test.cpp report/conditions_verdict_test.cpp
  report/paired_test.cpp)
target_link_libraries(test_report_compare PRIVATE gfobench::report)
target_compile_definitions(test_report_compare PRIVATE GFOBENCH_PATH="$<TARGET_FILE:gfobench>")
add_dependencies(test_report_compare gfobench)
# Smoke runs of the benchmark programs (bench/), every benchmark once, so they cannot
# rot; Google Benchmark 1.7 takes the minimum time as plain seconds ("0.001s" came with 1.8).
if(TARGET problem_benchmark)
  add_test(NAME problem_benchmark_smoke COMMAND problem_benchmark --benchmark_min_time=0.001)
  # Without the three whose linear algebra grows as n^3 per step, whose one 40-D run takes
  # 10-70 s (BOBYQA, COBYLA, MLSL around BOBYQA); at 10-D they run.
  add_test(NAME solver_benchmark_smoke COMMAND solver_benchmark --benchmark_min_time=0.001
    "--benchmark_filter=-overhead/(nlopt-bobyqa|nlopt-cobyla|nlopt-mlsl-lds)/sphere-40")
endif()
gfo_test(test_campaign
  campaign/analysis_test.cpp
  campaign/campaign_file_test.cpp
  campaign/coco_protocol_test.cpp
  campaign/bbob_analysis_test.cpp
  campaign/results_test.cpp
  campaign/runner_test.cpp
  campaign/statistics_test.cpp
  campaign/journal_test.cpp
  campaign/merge_test.cpp
  campaign/footprint_test.cpp
  campaign/launch_test.cpp
  campaign/conditions_test.cpp)
target_link_libraries(test_campaign PRIVATE gfobench::campaign)
target_compile_definitions(test_campaign PRIVATE GFOBENCH_BINARY="$<TARGET_FILE:gfobench>"
  GFO_BASELINE_RESULTS="${PROJECT_SOURCE_DIR}/results/baseline-default/results.json")
add_dependencies(test_campaign gfobench)
gfo_test(test_report_html report/html_report_test.cpp)
target_link_libraries(test_report_html PRIVATE gfobench::report)
gfo_test(test_report_sections report/report_section_test.cpp)
target_link_libraries(test_report_sections PRIVATE gfobench::report)
gfo_test(test_report_history report/history_test.cpp)
target_link_libraries(test_report_history PRIVATE gfobench::report)
gfo_test(test_cmaes solvers/cmaes_test.cpp)
gfo_test(test_pagmo solvers/pagmo_solver_test.cpp)
gfo_test(test_nlopt_local solvers/nlopt_local_test.cpp)
gfo_test(test_report_renderers report/renderers_test.cpp)
gfo_test(test_report_styles report/styles_test.cpp)
target_link_libraries(test_report_styles PRIVATE gfobench::report)
target_link_libraries(test_report_renderers PRIVATE gfobench::report)
gfo_test(test_ga solvers/ga_test.cpp)
gfo_test(test_ga_frame solvers/ga_frame_test.cpp)
gfo_test(test_geometric solvers/geometric_test.cpp)
gfo_test(test_mc_reduce solvers/mc_reduce_test.cpp)
if(TARGET campaign_benchmark)
  add_test(NAME campaign_benchmark_smoke COMMAND campaign_benchmark --benchmark_min_time=0.001)
endif()
# The gfobench program run as a user runs it: messages and exit statuses.
gfo_test(test_cli cli/command_line_test.cpp cli/interrupt_scope_test.cpp)
target_link_libraries(test_cli PRIVATE gfobench::cli)
target_compile_definitions(test_cli PRIVATE GFOBENCH_BINARY="$<TARGET_FILE:gfobench>")
add_dependencies(test_cli gfobench)
gfo_test(test_report_gnuplot report/gnuplot_test.cpp)
target_link_libraries(test_report_gnuplot PRIVATE gfobench::report gfobench::campaign)
target_compile_definitions(test_report_gnuplot PRIVATE GFOBENCH_BINARY="$<TARGET_FILE:gfobench>")
add_dependencies(test_report_gnuplot gfobench)
# The package: install this build tree into a temporary prefix, build examples/user_project
# against it alone and run it (scripts/test-install.sh). It compiles the example, so it gets
# a generous timeout; it needs the whole build (the install takes every installed target).
if(GFO_INSTALL AND TARGET gfobench)
  add_test(NAME install_and_use_package
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test-install.sh --no-build ${PROJECT_BINARY_DIR})
  set_tests_properties(install_and_use_package PROPERTIES TIMEOUT 1200 LABELS "install;slow")
endif()
# The Python module (python/): its unit tests, and the SciPy example in its quick mode with its
# HTML report (gnuplot), run by the interpreter the module was built for, with the build's
# package first on PYTHONPATH.
if(TARGET gfo_python)
  add_test(NAME python_gfobench
    COMMAND ${GFO_PYTHON_INTERPRETER} -m unittest -v test_gfobench
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_example_scipy
    COMMAND ${GFO_PYTHON_INTERPRETER} ${PROJECT_SOURCE_DIR}/examples/python/benchmark_scipy.py
      --quick --report --out ${CMAKE_CURRENT_BINARY_DIR}/python_example_scipy)
  # Result sets as data frames, the analysis, plots and the report (pandas, matplotlib, gnuplot).
  add_test(NAME python_results
    COMMAND ${GFO_PYTHON_INTERPRETER} -m unittest -v test_results
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_gfobench python_results python_example_scipy PROPERTIES
    ENVIRONMENT "PYTHONPATH=${GFO_PYTHON_PATH};GFOBENCH_PROGRAM=$<TARGET_FILE:gfobench>;PYTHONDONTWRITEBYTECODE=1")
  # A rerun of the example resumes its journal: start it afresh each time.
  add_test(NAME python_example_scipy_clean
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/python_example_scipy)
  set_tests_properties(python_example_scipy_clean PROPERTIES FIXTURES_SETUP python_example_out)
  set_tests_properties(python_example_scipy PROPERTIES FIXTURES_REQUIRED python_example_out)
  # The notebook example (numpy CMA-ES against cmaes and ga on BBOB f1-f24, 5-D), quick mode:
  # it exits 1 unless every trial ran and its ECDF figure was written.
  add_test(NAME python_example_bbob_notebook
    COMMAND ${GFO_PYTHON_INTERPRETER} ${PROJECT_SOURCE_DIR}/examples/python/bbob_notebook.py
      --quick --out ${CMAKE_CURRENT_BINARY_DIR}/python_example_bbob_notebook)
  add_test(NAME python_example_bbob_notebook_clean
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/python_example_bbob_notebook)
  set_tests_properties(python_example_bbob_notebook_clean PROPERTIES
    FIXTURES_SETUP python_notebook_out)
  set_tests_properties(python_example_bbob_notebook PROPERTIES
    FIXTURES_REQUIRED python_notebook_out
    ENVIRONMENT "PYTHONPATH=${GFO_PYTHON_PATH};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  # The package as pip builds it: pip install . into a fresh venv, the Python suite against the
  # installed package, pip wheel . into a second venv (tests/python/pip_install_test.sh). It
  # links this tree's library (installed into a prefix, as install_and_use_package does: one at
  # a time, both write install_manifest.txt) and compiles only the module, through ccache.
  if(GFO_INSTALL AND TARGET gfobench)
    add_test(NAME python_pip_install
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_test.sh ${PROJECT_BINARY_DIR}
        ${CMAKE_CURRENT_BINARY_DIR}/python_pip_install)
    set_tests_properties(python_pip_install PROPERTIES TIMEOUT 1200 LABELS pip
      RESOURCE_LOCK gfo_install_tree)
    if(TEST install_and_use_package)
      set_tests_properties(install_and_use_package PROPERTIES RESOURCE_LOCK gfo_install_tree)
    endif()
  endif()
endif()
gfo_test(test_solver_options solvers/options_test.cpp)
target_link_libraries(test_solver_options PRIVATE gfobench::cli)
gfo_test(test_export export/export_test.cpp export/coco_logger_test.cpp export/format_test.cpp)
target_link_libraries(test_export PRIVATE gfobench::export gfobench::common)
# The files COCO's own bbob logger wrote, with their provenance (README.md there).
target_compile_definitions(test_export PRIVATE
  GFO_COCO_LOGGER_DIR="${PROJECT_SOURCE_DIR}/tests/data/coco-logger")
# The small BBOB campaign end to end: run, report, both exports read back (needs gnuplot).
add_test(NAME bbob_campaign_exports COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/export/bbob_campaign_test.sh
  $<TARGET_FILE:gfobench> ${CMAKE_CURRENT_SOURCE_DIR}/export/check_exports.py
  ${CMAKE_CURRENT_BINARY_DIR}/bbob_campaign_exports)
# The teaching page's server and page (studio/).
add_subdirectory(studio)
# gfobench run under mpirun, only where MPI is found: the trials of 1, 2 and 3 ranks are those
# of one process; a killed job, or one rank killed, resumes; a bad campaign is reported once.
# Ranks are oversubscribed (the 2-core CI machine runs 3); one such test at a time.
if(GFO_MPI AND MPIEXEC_EXECUTABLE)
  find_program(GFO_TEST_PYTHON3 NAMES python3 REQUIRED)
  foreach(check "same;1;2" "same;2;1" "same;3;2" "resume" "rank-dies" "bad-campaign")
    string(REPLACE ";" "_" name "mpi_run_${check}")
    add_test(NAME ${name}
      COMMAND ${GFO_TEST_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/campaign/mpi_run_test.py
        $<TARGET_FILE:gfobench> ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/${name}
        ${check})
    set_tests_properties(${name} PROPERTIES TIMEOUT 300 RESOURCE_LOCK gfo_mpi LABELS mpi)
  endforeach()
endif()
add_subdirectory(cost)
