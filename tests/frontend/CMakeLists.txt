# Front-end unit tests: one stage at a time, table-driven.
add_executable(frontend_tests
    lexer_test.cpp
    parser_test.cpp
    checker_test.cpp
    evaluator_test.cpp
    glsl_emitter_test.cpp
    golden_glsl.cpp
    golden_glsl_test.cpp
    model_info_test.cpp
    diagnostics_test.cpp
    reference_models_test.cpp
    attributes_model_test.cpp
    model_coverage_test.cpp
    limits_test.cpp)
target_link_libraries(frontend_tests PRIVATE hf2glsl_core GTest::gtest_main hfsketch_warnings)
target_compile_definitions(frontend_tests PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_REFERENCE_DIR="${HFSKETCH_REFERENCE_DIR}"
    HFSKETCH_ATTRIBUTES_DIR="${PROJECT_SOURCE_DIR}/tests/attributes"
    HFSKETCH_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
    HFSKETCH_GLSL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/glsl/library")
gtest_discover_tests(frontend_tests DISCOVERY_TIMEOUT 60)

# The hf2glsl command itself, end to end.
add_test(NAME hf2glsl_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hf2glsl_cli_test.sh
    $<TARGET_FILE:hf2glsl> ${HFSKETCH_OTHERS_MODELS_DIR} ${HFSKETCH_REFERENCE_DIR}
    ${HFSKETCH_MODELS_DIR})
