#!/usr/bin/env bash
# The README's hf2glsl library example (its CMakeLists.txt and main.cpp, taken from the README
# so that there is one copy), built against a copy installed into a temporary prefix: its GLSL
# and its f at the origin are hf2glsl's.
# Usage: install_library_test.sh BUILD_DIR BUILD_HFSKETCH SOURCE_DIR HF2GLSL
# shellcheck source=tests/install/install_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/install_common.sh"
hf2glsl=$4
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
check "cmake --install exits 0" test $? -eq 0
# The fenced block after the README line "<!-- library example: FILE -->".
readme_block() {
    awk -v marker="<!-- library example: $1 -->" '
        $0 == marker { found = 1; next }
        found && /^```/ { if (inside) exit; inside = 1; next }
        inside { print }' "$source_dir/README.md"
}
mkdir "$work/example"
readme_block CMakeLists.txt > "$work/example/CMakeLists.txt"
readme_block main.cpp > "$work/example/main.cpp"
check "the README has the example's CMakeLists.txt" grep -q 'find_package(hf2glsl' "$work/example/CMakeLists.txt"
check "the README has the example's main.cpp" grep -q 'hf::compile' "$work/example/main.cpp"
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S "$work/example" -B "$work/example/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" 2>&1
check "the example configures against the installed copy" test $? -eq 0
cmake --build "$work/example/build" > "$work/build.log" 2>&1
check "the example builds" test $? -eq 0 || cat "$work/configure.log" "$work/build.log"
sphere=$source_dir/models/sphere.hf
"$work/example/build/hf_example" "$sphere" > "$work/example.txt"
check "the example exits 0" test $? -eq 0
"$hf2glsl" "$sphere" > "$work/expected.txt"
echo "f(0, 0, 0) = $(echo 0 0 0 | "$hf2glsl" --eval "$sphere")" >> "$work/expected.txt"
check "the example prints hf2glsl's GLSL and f at the origin" diff "$work/expected.txt" "$work/example.txt"
finish_checks "the hf2glsl library works installed"
