#!/usr/bin/env bash
# Rewrites tests/golden/*.glsl from the current emitter and library (each the model's own code,
# with a line naming each piece of glsl/library/ it pulls in); review `git diff` after.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
hfsketch_setup
HFSKETCH_UPDATE_GOLDEN=1 "$HFSKETCH_BUILD_DIR/tests/frontend/frontend_tests" \
    --gtest_filter='*MatchesGoldenGlsl*' > /dev/null
git -C "$hfsketch_root" status --short tests/golden
