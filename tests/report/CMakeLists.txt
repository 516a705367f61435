# The compare tests time runs of the program: SERIAL, away from the load of parallel tests.
gfo_test(test_report_compare SERIAL compare_test.cpp conditions_verdict_test.cpp paired_test.cpp
  LINK gfobench::report)
target_compile_definitions(test_report_compare PRIVATE GFOBENCH_PATH="$<TARGET_FILE:gfobench>")
add_dependencies(test_report_compare gfobench)
gfo_test(test_report_mann_whitney mann_whitney_test.cpp LINK gfobench::report)
gfo_test(test_report_html html_report_test.cpp LINK gfobench::report)
gfo_test(test_report_sections report_section_test.cpp LINK gfobench::report)
gfo_test(test_report_history history_test.cpp LINK gfobench::report)
gfo_test(test_report_renderers renderers_test.cpp LINK gfobench::report)
gfo_test(test_report_styles styles_test.cpp LINK gfobench::report)
gfo_test(test_report_gnuplot gnuplot_test.cpp LINK gfobench::report gfobench::campaign)
target_compile_definitions(test_report_gnuplot PRIVATE GFOBENCH_BINARY="$<TARGET_FILE:gfobench>")
add_dependencies(test_report_gnuplot gfobench)
