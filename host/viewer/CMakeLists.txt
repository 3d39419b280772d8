# The real-time viewer (`hfsketch view`): a GLFW window that shows the GpuRenderer's (or the CPU
# reference's) picture,
# mouse and key controls, hot reload of the model file and screenshots. Built when GLFW is
# found (host/CMakeLists.txt).
add_library(hfsketch_viewer STATIC
    viewer.cpp
    camera_controls.cpp
    cpu_pictures.cpp
    picture_source.cpp
    key_bindings.cpp
    key_overlay.cpp
    key_overlay_geometry.cpp
    hot_reload.cpp
    presenter.cpp
    viewer_program.cpp
    screenshot.cpp
    window_title.cpp)
target_compile_features(hfsketch_viewer PUBLIC cxx_std_20)
# stb_easy_font, the overlay's letters (libstb-dev, found by host/render/).
target_include_directories(hfsketch_viewer SYSTEM PRIVATE ${HFSKETCH_STB_INCLUDE_DIR})
target_link_libraries(hfsketch_viewer
    PUBLIC hfsketch_renderer hfsketch_window glfw
    PRIVATE hfsketch_warnings)
