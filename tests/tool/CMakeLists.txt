# Unit tests of the hfsketch command's parts that need no GL: --frames and the progress line
# (with an injected clock, so no test sleeps).
add_executable(tool_unit_test frame_range_test.cpp progress_line_test.cpp)
target_link_libraries(tool_unit_test
    PRIVATE hfsketch_tool_parts GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(tool_unit_test TEST_PREFIX "tool.")
