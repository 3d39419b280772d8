#!/usr/bin/env bash
# The poster benchmark (README.md, "Posters"): builds hfsketch, renders each model once small
# (so that no row pays for a cold shader cache), then the sphere at 1024x1024, 2048x2048 and
# 8192x8192 and the chair at A1 300 dpi (7016x9933) in the default style, each under
# /usr/bin/time, and prints seconds, microseconds per pixel, peak resident memory (MiB), tiles,
# and the time per pixel over the 1024x1024 one's (the baseline, run first in this script).
# With --full also the sphere at 16384x16384 (some minutes). Extra arguments go to every
# `hfsketch render` (e.g. --backend cpu, --tile-size N).
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$hfsketch_root"
full=0
if [ "${1:-}" = "--full" ]; then
    full=1
    shift
fi
hfsketch_install_packages time
hfsketch_build --target hfsketch
hfsketch=$HFSKETCH_BUILD_DIR/host/hfsketch
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cases=("models/sphere.hf 1024x1024" "models/sphere.hf 2048x2048" "models/sphere.hf 8192x8192"
    "models/chair.hf 7016x9933")
if [ "$full" -eq 1 ]; then
    cases+=("models/sphere.hf 16384x16384")
fi
# A small render of each model first, so that no row pays for a cold shader cache.
for model in models/sphere.hf models/chair.hf; do
    "$hfsketch" render "$model" --size 64x64 -o "$work/warm.png" --quiet "$@"
done
printf '%-18s %-12s %9s %11s %9s %6s %8s\n' model size seconds "us/pixel" "peak MiB" tiles ratio
baseline=""
for entry in "${cases[@]}"; do
    read -r model size <<<"$entry"
    /usr/bin/time -f '%e %M' -o "$work/time.txt" "$hfsketch" render "$model" --size "$size" \
        -o "$work/poster.png" --stats --quiet "$@" 2> "$work/stats.txt"
    read -r seconds kib < "$work/time.txt"
    pixels=$(( ${size%x*} * ${size#*x} ))
    tiles=$(grep -o '"tiles":[0-9]*,' "$work/stats.txt" | head -n 1 | tr -dc '0-9')
    per_pixel=$(awk -v s="$seconds" -v p="$pixels" 'BEGIN { printf "%.4f", s * 1e6 / p }')
    baseline=${baseline:-$per_pixel}
    printf '%-18s %-12s %9s %11s %9.0f %6s %8.2f\n' "$(basename "$model")" "$size" "$seconds" \
        "$per_pixel" "$(awk -v k="$kib" 'BEGIN { print k / 1024 }')" "$tiles" \
        "$(awk -v a="$per_pixel" -v b="$baseline" 'BEGIN { print a / b }')"
done
