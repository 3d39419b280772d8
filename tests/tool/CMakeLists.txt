# The machine-readable output of hfsketch: the --stats line and the bench JSON, parsed back.
add_executable(tool_tests json_output_test.cpp)
target_link_libraries(tool_tests PRIVATE hfsketch_json_output GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(tool_tests TEST_PREFIX "tool." DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
