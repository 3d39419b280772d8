#!/usr/bin/env bash
# The speed benchmark (README.md, "Benchmark"): builds hfsketch, then runs `hfsketch bench` on
# the sphere, the chair, the ant and the tiger of models/ at 600x600 in strokes and dither8,
# and prints the table; the numbers and the machine go to bench.json in the repository root.
# Arguments go to `hfsketch bench` (e.g. --json FILE, --runs N, --search-size N, model files);
# paths in them are relative to the repository root. The same command runs on a machine with a
# GPU, where EGL picks its driver instead of llvmpipe.
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$hfsketch_root"
hfsketch_install_packages
hfsketch_build --target hfsketch
exec "$HFSKETCH_BUILD_DIR/host/hfsketch" bench "$@"
