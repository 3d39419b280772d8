# Viewer tests (built when GLFW is found, as the viewer): viewer_unit_test checks the camera
# controls, keys, the H overlay's list, hot reload, titles and the camera's zoom and pan without a
# window; viewer_overlay_test draws the H overlay offscreen;
# hfsketch_view runs `hfsketch view` end to end under an Xvfb of its own (skipped when Xvfb is
# not installed) and compares its screenshots with `hfsketch render` through image_compare;
# fake_input drives its mouse and keys through XTEST. hfsketch_view_garbage writes 200 seeded
# corruptions of the model while the viewer runs, then a good model, which must be shown.
if(NOT TARGET hfsketch_viewer)
    return()
endif()

add_executable(viewer_unit_test
    camera_controls_test.cpp
    key_bindings_test.cpp
    key_overlay_geometry_test.cpp
    hot_reload_test.cpp
    window_title_test.cpp)
target_link_libraries(viewer_unit_test
    PRIVATE hfsketch_viewer GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(viewer_unit_test TEST_PREFIX "viewer." DISCOVERY_TIMEOUT 60)

# The H overlay drawn offscreen through EGL (Mesa's llvmpipe here).
add_executable(viewer_overlay_test key_overlay_test.cpp)
target_link_libraries(viewer_overlay_test
    PRIVATE hfsketch_viewer GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(viewer_overlay_test TEST_PREFIX "viewer." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS gpu ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")

add_executable(image_compare image_compare.cpp)
target_link_libraries(image_compare PRIVATE render_test_support hfsketch_warnings)
add_executable(fake_input fake_input.cpp)
target_compile_features(fake_input PRIVATE cxx_std_20)
target_link_libraries(fake_input PRIVATE ${CMAKE_DL_LIBS} hfsketch_warnings)

add_test(NAME hfsketch_view
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh $<TARGET_FILE:hfsketch>
            $<TARGET_FILE:image_compare> $<TARGET_FILE:fake_input> ${PROJECT_SOURCE_DIR}/models
            ${CMAKE_CURRENT_BINARY_DIR}/diffs)
set_tests_properties(hfsketch_view PROPERTIES LABELS gpu SKIP_RETURN_CODE 77 TIMEOUT 1500
                                               ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")

add_test(NAME hfsketch_view_garbage
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_garbage_test.sh $<TARGET_FILE:hfsketch>
            $<TARGET_FILE:image_compare> ${PROJECT_SOURCE_DIR}/models
            ${CMAKE_CURRENT_BINARY_DIR}/diffs)
set_tests_properties(hfsketch_view_garbage PROPERTIES LABELS gpu SKIP_RETURN_CODE 77 TIMEOUT 1500
                                                       ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")
