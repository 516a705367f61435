gfo_test(test_export export_test.cpp coco_logger_test.cpp format_test.cpp
  LINK gfobench::export gfobench::common)
# The files COCO's own bbob logger wrote, with their provenance (README.md there).
target_compile_definitions(test_export PRIVATE
  GFO_COCO_LOGGER_DIR="${PROJECT_SOURCE_DIR}/tests/data/coco-logger")
# The small BBOB campaign end to end: run, report, both exports read back (needs gnuplot).
add_test(NAME bbob_campaign_exports COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bbob_campaign_test.sh
  $<TARGET_FILE:gfobench> ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.py
  ${CMAKE_CURRENT_BINARY_DIR}/bbob_campaign_exports)
