# GPU renderer tests through Mesa's software GL (EGL surfaceless / llvmpipe, OSMesa):
# render_gpu_test compares every style on every project model with the CPU reference and tests
# the GpuRenderer itself; hfsketch_cli checks the command end to end.
add_executable(render_gpu_test backend_choice_test.cpp gpu_vs_cpu_test.cpp gpu_renderer_test.cpp
    lines_test.cpp
    hatching_test.cpp face_on_test.cpp swim_test.cpp resumed_blocks_test.cpp svg_lines_test.cpp
    region_render_gpu_test.cpp colour_test.cpp colour_strokes_test.cpp watercolour_test.cpp)
target_link_libraries(render_gpu_test
    PRIVATE hfsketch_renderer render_test_support GTest::gtest_main hfsketch_warnings)
target_compile_definitions(render_gpu_test PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_ATTRIBUTES_DIR="${PROJECT_SOURCE_DIR}/tests/attributes"
    HFSKETCH_RENDER_DIFF_DIR="${CMAKE_CURRENT_BINARY_DIR}/diffs")
gtest_discover_tests(render_gpu_test TEST_PREFIX "render_gpu."
                     NO_PRETTY_VALUES
                     PROPERTIES LABELS gpu ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")

add_test(NAME hfsketch_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hfsketch_cli_test.sh
    $<TARGET_FILE:hfsketch> ${PROJECT_SOURCE_DIR}/models)
set_tests_properties(hfsketch_cli
    PROPERTIES LABELS gpu ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")

# The default (interval) marching of the shaders against their dense reference, every pixel at
# 300x300 of every model of models/ and HFSKETCH_OTHERS_MODELS_DIR.
add_executable(hit_mask_test hit_mask_test.cpp ../gpu/model_cases.cpp)
target_link_libraries(hit_mask_test PRIVATE hfsketch_renderer GTest::gtest_main hfsketch_warnings)
target_compile_definitions(hit_mask_test PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid"
    HFSKETCH_RENDER_DIFF_DIR="${CMAKE_CURRENT_BINARY_DIR}/diffs")
gtest_discover_tests(hit_mask_test TEST_PREFIX "hit_mask."
                     NO_PRETTY_VALUES
                     PROPERTIES LABELS gpu ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")

# tape_render_test: the renderer on the tape interpreter against the model's GLSL (docs/tape.md).
add_executable(tape_render_test tape_render_test.cpp)
target_link_libraries(tape_render_test
    PRIVATE hfsketch_renderer render_test_support GTest::gtest_main hfsketch_warnings)
target_compile_definitions(tape_render_test PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_RENDER_DIFF_DIR="${CMAKE_CURRENT_BINARY_DIR}/diffs")
gtest_discover_tests(tape_render_test TEST_PREFIX "tape_render." NO_PRETTY_VALUES
                     PROPERTIES LABELS gpu ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")
