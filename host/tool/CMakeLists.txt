# What the commands print and write that needs no GL (the --stats line, the bench table and
# JSON), a library of its own for tests/tool.
add_library(hfsketch_tool_output STATIC
    json_output.cpp stats_json.cpp peak_memory.cpp bench/bench_json.cpp bench/bench_table.cpp bench/measures.cpp)
target_link_libraries(hfsketch_tool_output
    PUBLIC hfsketch_render_core hfsketch_cli nlohmann_json::nlohmann_json
    PRIVATE hfsketch_warnings)

# The parts of the command that its unit tests (tests/tool/) reach without a GL: --frames and
# the progress line.
find_package(Threads REQUIRED)
add_library(hfsketch_tool_parts STATIC frame_range.cpp progress_line.cpp ticker.cpp)
target_compile_features(hfsketch_tool_parts PUBLIC cxx_std_20)
target_include_directories(hfsketch_tool_parts PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hfsketch_tool_parts PUBLIC Threads::Threads PRIVATE hfsketch_warnings)

# The hfsketch command. It lands in <build>/host/hfsketch, where scripts/render.sh looks for it.
# bench/: `hfsketch bench`, a file per job (bench_command.cpp is its command line).
add_executable(hfsketch
    main.cpp render_options_cli.cpp render_command.cpp view_command.cpp bench_command.cpp
    gl_device_cli.cpp bench/bench_case.cpp bench/bench_render.cpp bench/lipschitz_search.cpp
    bench/machine.cpp bench/model_list.cpp bench/timed_command.cpp)
# hfsketch_cli: --version, and CLI11 (its include folder).
target_link_libraries(hfsketch
    PRIVATE hfsketch_renderer hfsketch_tool_output hfsketch_cli hfsketch_tool_parts
            hfsketch_warnings)
# `hfsketch view` opens a window when GLFW was found; without it, it says what to install.
if(TARGET hfsketch_viewer)
    target_link_libraries(hfsketch PRIVATE hfsketch_viewer)
    target_compile_definitions(hfsketch PRIVATE HFSKETCH_HAVE_GLFW)
endif()
set_target_properties(hfsketch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/host)
