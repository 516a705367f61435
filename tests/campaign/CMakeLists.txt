gfo_test(test_campaign
  analysis_test.cpp
  campaign_file_test.cpp
  coco_protocol_test.cpp
  bbob_analysis_test.cpp
  results_test.cpp
  runner_test.cpp
  statistics_test.cpp
  journal_test.cpp
  merge_test.cpp
  footprint_test.cpp
  launch_test.cpp
  conditions_test.cpp
  LINK gfobench::campaign)
target_compile_definitions(test_campaign PRIVATE GFOBENCH_BINARY="$<TARGET_FILE:gfobench>"
  GFO_BASELINE_RESULTS="${PROJECT_SOURCE_DIR}/results/baseline-default/results.json")
add_dependencies(test_campaign gfobench)
# gfobench run under mpirun, only where MPI is found: the trials of 1, 2 and 3 ranks are those
# of one process; a killed job, or one rank killed, resumes; a bad campaign is reported once.
# Ranks are oversubscribed (the 2-core CI machine runs 3); one such test at a time.
if(GFO_MPI AND MPIEXEC_EXECUTABLE)
  foreach(check "same;1;2" "same;2;1" "same;3;2" "resume" "rank-dies" "bad-campaign")
    string(REPLACE ";" "_" name "mpi_run_${check}")
    add_test(NAME ${name}
      COMMAND ${GFO_TEST_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_test.py
        $<TARGET_FILE:gfobench> ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/${name}
        ${check})
    set_tests_properties(${name} PROPERTIES TIMEOUT 300 RESOURCE_LOCK gfo_mpi LABELS mpi)
  endforeach()
endif()
