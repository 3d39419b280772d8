# The libFuzzer target (HFSKETCH_FUZZ=ON, clang only): scripts/fuzz.sh builds and runs it.
# hf2glsl_core is instrumented through hfsketch_warnings (see the top-level CMakeLists.txt);
# only this executable links libFuzzer's main.
add_executable(hf2glsl_fuzzer hf2glsl_fuzzer.cpp)
target_link_libraries(hf2glsl_fuzzer PRIVATE hf2glsl_core hfsketch_warnings)
target_compile_options(hf2glsl_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(hf2glsl_fuzzer PRIVATE -fsanitize=fuzzer)
