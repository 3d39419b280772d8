#!/usr/bin/env bash
# Rewrites glsl/library/perlin_tables.glsl from the CPU's Perlin tables (hf2glsl/library/
# perlin.cpp), then rebuilds so that the embedded copy is the new file; review `git diff` after.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
hfsketch_setup
HFSKETCH_UPDATE_PERLIN_TABLES=1 "$HFSKETCH_BUILD_DIR/tests/library/library_tests" \
    --gtest_filter='PerlinTables.GlslFileIsGeneratedFromTheCpuTables' > /dev/null
cmake --build "$HFSKETCH_BUILD_DIR"
git -C "$hfsketch_root" status --short glsl/library/perlin_tables.glsl
