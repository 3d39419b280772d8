# The hfsketch command. It lands in <build>/host/hfsketch, where scripts/render.sh looks for it.
find_path(HFSKETCH_CLI11_INCLUDE_DIR CLI/CLI.hpp)
if(NOT HFSKETCH_CLI11_INCLUDE_DIR)
    message(FATAL_ERROR "hfsketch: CLI/CLI.hpp not found (install libcli11-dev)")
endif()

add_executable(hfsketch main.cpp render_command.cpp)
target_include_directories(hfsketch SYSTEM PRIVATE ${HFSKETCH_CLI11_INCLUDE_DIR})
target_link_libraries(hfsketch PRIVATE hfsketch_renderer hfsketch_warnings)
set_target_properties(hfsketch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/host)
