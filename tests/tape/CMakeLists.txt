# The tape's encoding for the interpreter shader, on the CPU: register allocation and words.
add_executable(gpu_tape_tests gpu_tape_test.cpp)
target_link_libraries(gpu_tape_tests PRIVATE hf2glsl_core GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(gpu_tape_tests TEST_PREFIX "gpu_tape.")
