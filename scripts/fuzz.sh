#!/usr/bin/env bash
# Fuzzes the front end: builds tests/fuzz/hf2glsl_fuzzer (clang, libFuzzer, ASan and UBSan) in
# a build folder of its own and runs it for SECONDS seconds (default 60), starting from every
# model of models/ (models/others/ included) and tests/spec/ (copied into a temporary corpus,
# so the repository is never written). Prints the number of inputs run, and exits non-zero on any
# finding: a crash or sanitizer report, a leak, an input running over 10 s, or over 2 GiB of
# memory. libFuzzer saves the input of a finding as crash-*, leak-*, timeout-* or oom-* in the
# artifacts folder; rerun it with `BUILD/tests/fuzz/hf2glsl_fuzzer FILE`.
#
# Usage: scripts/fuzz.sh [SECONDS]
# Environment (besides BUILD_TYPE, default RelWithDebInfo here):
#   HFSKETCH_FUZZ_BUILD_DIR  build folder (default build-fuzz)
#   HFSKETCH_FUZZ_ARTIFACTS  where findings are saved (default: fuzz-artifacts in the build folder)
#   HFSKETCH_FUZZ_CORPUS     a corpus folder to keep and grow between runs (default: temporary)
set -euo pipefail
seconds=${1:-60}
if ! [[ $seconds =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ]; then
    echo "usage: scripts/fuzz.sh [SECONDS]" >&2
    exit 2
fi

# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$hfsketch_root"
export HFSKETCH_BUILD_DIR=${HFSKETCH_FUZZ_BUILD_DIR:-build-fuzz}
export BUILD_TYPE=${BUILD_TYPE:-RelWithDebInfo}
HFSKETCH_CMAKE_FLAGS="-DHFSKETCH_FUZZ=ON -DCMAKE_C_COMPILER=clang-14"
export HFSKETCH_CMAKE_FLAGS+=" -DCMAKE_CXX_COMPILER=clang++-14"
hfsketch_install_packages "${hfsketch_fuzz_packages[@]}"
hfsketch_build --target hf2glsl_fuzzer
fuzzer="$HFSKETCH_BUILD_DIR/tests/fuzz/hf2glsl_fuzzer"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
corpus=${HFSKETCH_FUZZ_CORPUS:-$work/corpus}
mkdir -p "$corpus"
# Seeds: each file under a name of its own (same-named files exist in several folders).
shopt -s globstar nullglob
# Not models/corpus/: its generated text.hf (6,784 statements) is a benchmark, not a seed.
seeds=(models/*.hf models/others/*.hf tests/spec/**/*.hf)
for seed in "${seeds[@]}"; do
    cp "$seed" "$corpus/seed_${seed//\//_}"
done
artifacts=${HFSKETCH_FUZZ_ARTIFACTS:-$HFSKETCH_BUILD_DIR/fuzz-artifacts}
mkdir -p "$artifacts"

symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
if [ -x "$symbolizer" ]; then
    export ASAN_SYMBOLIZER_PATH=$symbolizer UBSAN_SYMBOLIZER_PATH=$symbolizer
fi
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

echo "fuzz: ${#seeds[@]} seed models, $seconds s, findings go to $artifacts/"
log="$work/fuzz.log"
status=0
"$fuzzer" "$corpus" -dict=tests/fuzz/hyperfun.dict -max_total_time="$seconds" \
    -rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" >"$log" 2>&1 || status=$?

executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
if [ "$status" -ne 0 ]; then
    # The report: everything from the first sanitizer or libFuzzer error line on.
    sed -n '/^==[0-9]*==\|ERROR: libFuzzer\|^SUMMARY\|runtime error\|hf2glsl_fuzzer:/,$p' "$log" |
        head -n 200 >&2
    echo "fuzz: FAILED (exit status $status) after ${executed:-an unknown number of} inputs;" \
        "the input is in $artifacts/" >&2
    exit 1
fi
grep '^stat::' "$log" || true
echo "fuzz: no finding in $seconds s, ${executed:-?} inputs run"
