# Interval evaluation (docs/interval.md) on the CPU: the interface, and containment of the point
# values in the intervals over random boxes of every model (the folders of tests/gpu) and of
# every spec program.
add_library(hfsketch_test_boxes STATIC boxes.cpp)
target_link_libraries(hfsketch_test_boxes PUBLIC hf2glsl_core PRIVATE hfsketch_warnings)

add_executable(interval_tests interface_test.cpp containment_test.cpp tightness_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/gpu/model_cases.cpp)
target_link_libraries(interval_tests
    PRIVATE hf2glsl_core hfsketch_test_boxes GTest::gtest_main hfsketch_warnings)
target_compile_definitions(interval_tests PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid")
gtest_discover_tests(interval_tests TEST_PREFIX "interval."
                     NO_PRETTY_VALUES)
