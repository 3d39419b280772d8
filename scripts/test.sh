#!/usr/bin/env bash
# Builds hfsketch and runs every test. Arguments go to ctest: scripts/test.sh -R gpu
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
hfsketch_setup
ctest --test-dir "$HFSKETCH_BUILD_DIR" --output-on-failure -j"$(nproc)" "$@"
