# Instruction counts (scripts/instruction-count.sh, docs/instruction-counts.md): two runs of one
# binary count the same instructions in every workload, and the comparison gives its verdicts
# and exit statuses on hand-made files (the *.json here).
add_test(NAME cost_compare
  COMMAND ${GFO_TEST_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_test.py
    ${PROJECT_SOURCE_DIR}/scripts/instruction_count.py ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/cost_compare)
set_tests_properties(cost_compare PROPERTIES LABELS cost TIMEOUT 60)
find_program(GFO_VALGRIND valgrind)
if(TARGET instruction_count AND GFO_VALGRIND)
  # About 10 s a run under callgrind; RUN_SERIAL is not needed, counts do not see the load.
  add_test(NAME cost_same_counts
    COMMAND ${GFO_TEST_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/same_counts_test.py
      ${PROJECT_SOURCE_DIR}/scripts/instruction-count.sh ${PROJECT_BINARY_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/cost_same_counts $<IF:$<BOOL:${GFO_NATIVE}>,native,portable>)
  set_tests_properties(cost_same_counts PROPERTIES LABELS cost TIMEOUT 180 SKIP_RETURN_CODE 77)
elseif(TARGET instruction_count)
  message(STATUS "gfobench: valgrind not found; no test of instruction counts")
endif()
