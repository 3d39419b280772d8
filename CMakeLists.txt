cmake_minimum_required(VERSION 3.22)
project(hfsketch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HFSKETCH_WERROR "Treat warnings as errors (CI sets this)" OFF)
set(HFSKETCH_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, address, undefined or address,undefined")
option(HFSKETCH_FUZZ "Build the libFuzzer target (needs clang)" OFF)

# One interface target carries the warning flags (and sanitizers) for every target of the project.
add_library(hfsketch_warnings INTERFACE)
target_compile_options(hfsketch_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# GCC 12 reports std::string concatenation at -O3 as overlapping memcpy (GCC bug 105329), a
# false positive in libstdc++ that -Werror would turn into a failed build.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(hfsketch_warnings INTERFACE -Wno-restrict)
endif()
if(HFSKETCH_WERROR)
    target_compile_options(hfsketch_warnings INTERFACE -Werror)
endif()
if(HFSKETCH_SANITIZE)
    target_compile_options(hfsketch_warnings INTERFACE -fsanitize=${HFSKETCH_SANITIZE} -fno-omit-frame-pointer
                                                       -fno-sanitize-recover=all)
    target_link_options(hfsketch_warnings INTERFACE -fsanitize=${HFSKETCH_SANITIZE})
endif()

find_package(Threads REQUIRED)
# Debian's glslang package needs Threads found first.
find_package(glslang REQUIRED)
find_package(glm REQUIRED)

include(cmake/embed_glsl.cmake)

add_subdirectory(glsl)
add_subdirectory(hf2glsl)
add_subdirectory(host)

enable_testing()
add_subdirectory(tests)
