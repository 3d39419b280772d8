# The tape lowering (hf2glsl/tape/lower.hpp) against the tree evaluator.
add_executable(tape_tests
    tape_programs_test.cpp
    tape_models_test.cpp
    tape_expansions_test.cpp
    tape_ops_test.cpp
    tape_gradient_test.cpp)
target_link_libraries(tape_tests PRIVATE hf2glsl_core GTest::gtest_main hfsketch_warnings)
target_include_directories(tape_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tape_tests PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_REFERENCE_DIR="${HFSKETCH_REFERENCE_DIR}"
    HFSKETCH_POINTS_FILE="${PROJECT_SOURCE_DIR}/tests/models/points.txt"
    HFSKETCH_ATTRIBUTES_DIR="${PROJECT_SOURCE_DIR}/tests/attributes"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid")
gtest_discover_tests(tape_tests DISCOVERY_TIMEOUT 60)

# Numbers for docs/tape.md, built only when asked for (cmake --build build --target tape_speed).
add_executable(tape_speed EXCLUDE_FROM_ALL tape_speed.cpp)
target_link_libraries(tape_speed PRIVATE hf2glsl_core hfsketch_warnings)
