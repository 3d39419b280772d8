# What the two programs share on their command lines: the --version line and the man pages,
# bash completions and help check written from each program's CLI11 definitions.
find_path(HFSKETCH_CLI11_INCLUDE_DIR CLI/CLI.hpp)
if(NOT HFSKETCH_CLI11_INCLUDE_DIR)
    message(FATAL_ERROR "hfsketch: CLI/CLI.hpp not found (install libcli11-dev)")
endif()

# The commit is looked up on every build (not only at configure time), so that --version names
# the commit the programs were built from; the file changes only when the commit does.
set(HFSKETCH_GIT_COMMIT_CPP ${PROJECT_BINARY_DIR}/generated/hfsketch_git_commit.cpp)
add_custom_target(hfsketch_git_commit
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DOUTPUT=${HFSKETCH_GIT_COMMIT_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
    BYPRODUCTS ${HFSKETCH_GIT_COMMIT_CPP}
    COMMENT "Looking up the git commit for --version"
    VERBATIM)

add_library(hfsketch_cli STATIC
    version.cpp cli_tree.cpp man_page.cpp bash_completion.cpp help_texts.cpp docs_option.cpp
    ${HFSKETCH_GIT_COMMIT_CPP})
add_dependencies(hfsketch_cli hfsketch_git_commit)
target_compile_features(hfsketch_cli PUBLIC cxx_std_20)
target_include_directories(hfsketch_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(hfsketch_cli SYSTEM PUBLIC ${HFSKETCH_CLI11_INCLUDE_DIR})
target_compile_definitions(hfsketch_cli PRIVATE HFSKETCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(hfsketch_cli PRIVATE hfsketch_warnings)
