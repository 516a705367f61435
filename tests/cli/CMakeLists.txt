# The gfobench program run as a user runs it: messages and exit statuses.
gfo_test(test_cli command_line_test.cpp interrupt_scope_test.cpp LINK gfobench::cli)
target_compile_definitions(test_cli PRIVATE GFOBENCH_BINARY="$<TARGET_FILE:gfobench>")
add_dependencies(test_cli gfobench)
