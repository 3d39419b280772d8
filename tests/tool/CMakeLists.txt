# What hfsketch prints and writes: the --stats line and the bench JSON (parsed back), the bench
# table; and the timing helper.
add_executable(tool_tests json_output_test.cpp bench_table_test.cpp stopwatch_test.cpp)
target_link_libraries(tool_tests PRIVATE hfsketch_tool_output GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(tool_tests TEST_PREFIX "tool." DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
