gfo_test(test_common files_test.cpp format_test.cpp hash_test.cpp json_parse_test.cpp
  parameters_test.cpp LINK nlohmann_json::nlohmann_json)
