# Spec files: one behaviour per .hf file, with its expectation written inside (see README.md).
add_executable(spec_tests spec_runner.cpp)
target_link_libraries(spec_tests PRIVATE hf2glsl_core GTest::gtest_main hfsketch_warnings)
target_compile_definitions(spec_tests PRIVATE HFSKETCH_SPEC_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(spec_tests DISCOVERY_TIMEOUT 60)
