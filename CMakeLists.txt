cmake_minimum_required(VERSION 3.22)
project(hfsketch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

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
# The fuzzer (tests/fuzz, scripts/fuzz.sh) needs clang's libFuzzer. Its findings in hf2glsl_core
# count only if the library itself is instrumented: every target then gets the fuzzer's coverage
# hooks (fuzzer-no-link; only the fuzzer executable links libFuzzer's main) and, unless
# HFSKETCH_SANITIZE names others, AddressSanitizer and UBSan through the block below.
if(HFSKETCH_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "HFSKETCH_FUZZ=ON needs clang (CC=clang-14 CXX=clang++-14)")
    endif()
    if(NOT HFSKETCH_SANITIZE)
        set(HFSKETCH_SANITIZE address,undefined)
    endif()
    target_compile_options(hfsketch_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()
# A sanitizer build is for finding errors, so it is compiled at -O1 (the level ASan's authors
# recommend) with line tables only (all the reports' file:line need): the CI's ASan pass built
# in 20 minutes at -O2 -g on 2 cores, about half of that at -O1 with clang.
if(HFSKETCH_SANITIZE)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        set(hfsketch_sanitize_debug -gline-tables-only)
    else()
        set(hfsketch_sanitize_debug -g1)
    endif()
    target_compile_options(hfsketch_warnings INTERFACE -fsanitize=${HFSKETCH_SANITIZE} -fno-omit-frame-pointer
                                                       -fno-sanitize-recover=all -O1
                                                       ${hfsketch_sanitize_debug})
    target_link_options(hfsketch_warnings INTERFACE -fsanitize=${HFSKETCH_SANITIZE})
endif()

find_package(Threads REQUIRED)
# Debian's glslang package needs Threads found first.
find_package(glslang REQUIRED)
find_package(glm REQUIRED)
# The JSON of hfsketch render --stats and hfsketch bench (nlohmann-json3-dev).
find_package(nlohmann_json 3 REQUIRED)

include(cmake/embed_glsl.cmake)

add_subdirectory(glsl)
add_subdirectory(hf2glsl/cli)
add_subdirectory(hf2glsl)
add_subdirectory(host)
add_subdirectory(cmake/packaging)

enable_testing()
add_subdirectory(tests)
