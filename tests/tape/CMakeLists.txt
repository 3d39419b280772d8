# The tape lowering (hf2glsl/tape/lower.hpp) against the tree evaluator.
add_executable(tape_tests
    tape_programs_test.cpp
    tape_models_test.cpp
    tape_expansions_test.cpp
    tape_ops_test.cpp
    tape_gradient_test.cpp
    constant_arguments_test.cpp)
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

# The tape's interval evaluator and per-box simplification (docs/tape.md) on the CPU: containment
# over every operation, the simplified tapes' sign over tapes of many spheres, and both on every
# model that lowers.
add_executable(tape_interval_tests
    interval_evaluator_test.cpp
    simplify_test.cpp
    interval_models_test.cpp
    interval_hints_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/gpu/model_cases.cpp)
target_link_libraries(tape_interval_tests
    PRIVATE hf2glsl_core hfsketch_test_boxes GTest::gtest_main hfsketch_warnings)
target_compile_definitions(tape_interval_tests PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid")
gtest_discover_tests(tape_interval_tests TEST_PREFIX "tape_interval." NO_PRETTY_VALUES)

# The tape's encoding for the interpreter shader, on the CPU: register allocation and words, and
# the interpreter's case lists (interpreter_ops).
add_executable(gpu_tape_tests gpu_tape_test.cpp interpreter_ops_test.cpp)
target_link_libraries(gpu_tape_tests PRIVATE hf2glsl_core GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(gpu_tape_tests TEST_PREFIX "gpu_tape.")
