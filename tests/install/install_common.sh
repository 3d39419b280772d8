# shellcheck shell=bash
# Sourced by the install tests: arguments, a work folder removed on exit, `check`, and the
# build's render of the sphere that installed copies must reproduce byte for byte.
# Usage of the tests: TEST.sh BUILD_DIR BUILD_HFSKETCH SOURCE_DIR [MORE...]
set -u
build_dir=$1
build_hfsketch=$2
source_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=tests/check.sh
source "$(dirname "${BASH_SOURCE[0]}")/../check.sh"
# The installed programs must not need the shader files of the source tree.
unset HFSKETCH_GLSL_DIR
render_args=(--size 64x48 --style strokes)
"$build_hfsketch" render "$source_dir/models/sphere.hf" -o "$work/build.png" "${render_args[@]}"
