# The tape (docs/tape.md) on the CPU: the interval evaluator's containment over every operation,
# and the per-box simplification's sign over tapes of many spheres.
add_executable(tape_tests interval_evaluator_test.cpp simplify_test.cpp)
target_link_libraries(tape_tests
    PRIVATE hf2glsl_core hfsketch_test_boxes GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(tape_tests TEST_PREFIX "tape." NO_PRETTY_VALUES)
