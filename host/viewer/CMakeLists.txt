# The real-time viewer (`hfsketch view`): a GLFW window that shows the GpuRenderer's picture,
# mouse and key controls, hot reload of the model file and screenshots. Built when GLFW is
# found (host/CMakeLists.txt).
add_library(hfsketch_viewer STATIC
    viewer.cpp
    camera_controls.cpp
    key_bindings.cpp
    hot_reload.cpp
    presenter.cpp
    screenshot.cpp
    window_title.cpp)
target_compile_features(hfsketch_viewer PUBLIC cxx_std_20)
target_link_libraries(hfsketch_viewer
    PUBLIC hfsketch_renderer hfsketch_window glfw
    PRIVATE hfsketch_warnings)
