# What hfsketch prints and writes: the --stats line and the bench JSON (parsed back), the bench
# table; and the timing helper.
add_executable(tool_tests json_output_test.cpp bench_table_test.cpp stopwatch_test.cpp)
target_link_libraries(tool_tests PRIVATE hfsketch_tool_output GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(tool_tests TEST_PREFIX "tool." DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# Unit tests of the hfsketch command's parts that need no GL: --frames and the progress line
# (with an injected clock, so no test sleeps).
add_executable(tool_unit_test frame_range_test.cpp progress_line_test.cpp)
target_link_libraries(tool_unit_test
    PRIVATE hfsketch_tool_parts GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(tool_unit_test TEST_PREFIX "tool.")
