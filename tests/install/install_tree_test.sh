#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, moved elsewhere: the installed hfsketch renders
# the same bytes as the build's, every man page renders, --version and the completion work.
# Usage: install_tree_test.sh BUILD_DIR BUILD_HFSKETCH SOURCE_DIR VERSION
# shellcheck source=tests/install/install_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/install_common.sh"
version=$4
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
check "cmake --install exits 0" test $? -eq 0
# Moved, so that no path the build recorded leads back to it.
mv "$work/prefix" "$work/moved"
prefix=$work/moved
for file in bin/hfsketch bin/hf2glsl share/doc/hfsketch/README.md share/doc/hfsketch/models/sphere.hf \
    share/doc/hfsketch/docs/rendering.md share/bash-completion/completions/hfsketch \
    share/bash-completion/completions/hf2glsl lib/cmake/hf2glsl/hf2glsl-config.cmake \
    include/hf2glsl/compile.hpp; do
    check "installs $file" test -f "$prefix/$file"
done
(cd "$work" && "$prefix/bin/hfsketch" render "$prefix/share/doc/hfsketch/models/sphere.hf" \
    -o "$work/installed.png" "${render_args[@]}")
check "the installed hfsketch render exits 0" test $? -eq 0
check "the installed hfsketch renders the build's bytes" cmp "$work/build.png" "$work/installed.png"

for page in hfsketch hfsketch-render hfsketch-view hfsketch-bench hf2glsl; do
    MANWIDTH=1000 man -l -P cat "$prefix/share/man/man1/$page.1.gz" > "$work/$page.txt" 2> "$work/$page.err"
    check "man -l $page.1.gz exits 0" test $? -eq 0
    check "man -l $page.1.gz prints no warning" test ! -s "$work/$page.err"
    check "$page(1) has its title and a NAME section" grep -q "^${page^^}(1) .* ${page^^}(1)\$" \
        "$work/$page.txt"
    check "$page(1) has an OPTIONS section listing --help" grep -q '^ *-h, --help$' "$work/$page.txt"
done
check "hfsketch(1) lists the subcommands' pages" grep -q 'see hfsketch-render(1)' "$work/hfsketch.txt"
check "hfsketch-render(1) documents --output with its default-less type" \
    grep -q '^ *-o, --output TEXT$' "$work/hfsketch-render.txt"
check "hfsketch-render(1) gives defaults" grep -q '(default: 600x600)' "$work/hfsketch-render.txt"

commit='(git [0-9a-f]{12}(, with local changes)?|no git commit: not built from a git checkout)'
"$prefix/bin/hf2glsl" --version > "$work/hf2glsl.version"
check "hf2glsl --version exits 0" test $? -eq 0
check "hf2glsl --version is one line: name, version, commit" \
    test "$(grep -Ec "^hf2glsl $version \\($commit\\)\$" "$work/hf2glsl.version") $(wc -l < "$work/hf2glsl.version")" = "1 1"
"$prefix/bin/hfsketch" --version > "$work/hfsketch.version"
check "hfsketch --version exits 0" test $? -eq 0
check "hfsketch --version names version and commit, then the GL" test -z "$(diff \
    <(sed -E "1s/^hfsketch $version \\($commit\\)\$/VERSION/; 2s/^GL: EGL, [^:]+: [^,]+, .+, OpenGL [0-9]\\.[0-9].*\$/GL/" \
        "$work/hfsketch.version") <(printf 'VERSION\nGL\n'))"

# The completion, as bash runs it.
completion() {
    # shellcheck disable=SC1090
    source "$prefix/share/bash-completion/completions/$1"
    shift
    COMP_WORDS=("$@")
    COMP_CWORD=$(($# - 1))
    "_${COMP_WORDS[0]}"
    echo "${COMPREPLY[*]}"
}
check "completes a subcommand" test "$(completion hfsketch hfsketch ren)" = render
check "completes a subcommand's option" test "$(completion hfsketch hfsketch render --outp)" = --output
check "completes hf2glsl's options" test "$(completion hf2glsl hf2glsl --dump)" = "--dump-tokens --dump-ast --dump-tape"
finish_checks "the installed tree works on its own"
