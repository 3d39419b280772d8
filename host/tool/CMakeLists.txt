# The hfsketch command. It lands in <build>/host/hfsketch, where scripts/render.sh looks for it.
find_path(HFSKETCH_CLI11_INCLUDE_DIR CLI/CLI.hpp)
if(NOT HFSKETCH_CLI11_INCLUDE_DIR)
    message(FATAL_ERROR "hfsketch: CLI/CLI.hpp not found (install libcli11-dev)")
endif()

add_executable(hfsketch
    main.cpp render_options_cli.cpp render_command.cpp view_command.cpp bench_command.cpp
    gl_device_cli.cpp json_text.cpp)
target_include_directories(hfsketch SYSTEM PRIVATE ${HFSKETCH_CLI11_INCLUDE_DIR})
target_link_libraries(hfsketch PRIVATE hfsketch_renderer hfsketch_warnings)
# `hfsketch view` opens a window when GLFW was found; without it, it says what to install.
if(TARGET hfsketch_viewer)
    target_link_libraries(hfsketch PRIVATE hfsketch_viewer)
    target_compile_definitions(hfsketch PRIVATE HFSKETCH_HAVE_GLFW)
endif()
set_target_properties(hfsketch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/host)
