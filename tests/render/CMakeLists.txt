# Render tests on the CPU: the shared render math, and the CPU reference against closed-form
# answers (the sphere) and against itself only for determinism. render_test_support (image
# comparison with PNGs on failure) is for the GPU-vs-CPU tests as well.
add_library(render_test_support STATIC image_diff.cpp)
target_link_libraries(render_test_support
    PUBLIC hfsketch_render_core GTest::gtest
    PRIVATE hfsketch_warnings)

add_executable(render_tests
    camera_test.cpp
    hash_test.cpp
    bayer_test.cpp
    stroke_rules_test.cpp
    colour_strokes_rules_test.cpp
    lighting_test.cpp
    png_io_test.cpp
    outline_test.cpp
    line_paths_test.cpp
    sphere_analytic_test.cpp
    render_paths_test.cpp
    determinism_test.cpp
    region_render_test.cpp
    driver_log_test.cpp
    tile_tapes_test.cpp
    cpu_tape_test.cpp
    watercolour_test.cpp)
target_link_libraries(render_tests
    PRIVATE render_test_support hfsketch_render_core GTest::gtest_main hfsketch_warnings)
target_compile_definitions(render_tests PRIVATE
    HFSKETCH_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    HFSKETCH_RENDER_DIFF_DIR="${CMAKE_CURRENT_BINARY_DIR}/diffs")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# The default (interval) marching against the dense reference on every model of models/ and
# HFSKETCH_OTHERS_MODELS_DIR (tests/CMakeLists.txt), on a lattice of rays per model.
add_executable(marching_tests marching_test.cpp ../gpu/model_cases.cpp)
target_link_libraries(marching_tests
    PRIVATE hfsketch_render_core GTest::gtest_main hfsketch_warnings)
target_compile_definitions(marching_tests PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid"
    HFSKETCH_RENDER_DIFF_DIR="${CMAKE_CURRENT_BINARY_DIR}/diffs")
gtest_discover_tests(marching_tests DISCOVERY_TIMEOUT 60)
