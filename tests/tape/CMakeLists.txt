# The tape's interval evaluator and per-box simplification (docs/tape.md) on the CPU: containment
# over every operation, and the simplified tapes' sign over tapes of many spheres.
add_executable(tape_interval_tests interval_evaluator_test.cpp simplify_test.cpp)
target_link_libraries(tape_interval_tests
    PRIVATE hf2glsl_core hfsketch_test_boxes GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(tape_interval_tests TEST_PREFIX "tape_interval." NO_PRETTY_VALUES)
