#!/usr/bin/env bash
# `hfsketch view` survives a stream of garbage edits of its model file (issue 6, item 6): while
# the viewer shows models/sphere.hf, 200 corruptions of it are written over the file (byte
# flips, deletions, truncations, inserted garbage bytes and HyperFun tokens, duplicated chunks;
# one to three per version, from a seeded generator, so a run is reproducible), half in place
# (truncate and write, so the viewer may read a half-written file) and half through a renamed
# temporary, as editors save. After each one the test waits until the viewer has drawn two
# frames after the write (seen through its --screenshot-every files), so every version is read. Then models/torus.hf is saved: the viewer
# must still run, show the torus as `hfsketch render` draws it, and exit 0 on SIGTERM.
# Usage: viewer_garbage_test.sh HFSKETCH IMAGE_COMPARE MODELS_DIR DIFF_DIR [SEED]
# Exit status 77 (skipped) when Xvfb is not installed.
set -u
hfsketch=$1
image_compare=$2
models=$3
diffs=$4
seed=${5:-6}
# shellcheck source=tests/viewer/xvfb_harness.sh
source "$(dirname "${BASH_SOURCE[0]}")/xvfb_harness.sh"
# Bytes, not characters: ${text:i:n} must count bytes whatever the locale.
export LC_ALL=C
start_xvfb

versions=200
options=(--style shaded --size 64x64)
live=$work/live.hf
original=$(< "$models/sphere.hf")
printf '%s\n' "$original" > "$live"
"$hfsketch" render "$models/torus.hf" -o "$work/good.png" "${options[@]}" 2> "$work/render.err"
check "render of the good model exits 0" test $? -eq 0

# Every 10th frame is written (as shots/shot_F.png); only the newest is kept, so the folder
# stays small however fast the viewer draws.
every=10
mkdir "$work/shots"
start_viewer "$work/view.err" "$live" "${options[@]}" --screenshot "$work/shots/shot_%d.png" \
    --screenshot-every "$every"
# The frame of the newest screenshot (0 before the first); deletes the older ones listed with
# it (not those written since: the caller may be about to wait for one of them).
newest_frame() {
    local frames=()
    mapfile -t frames < <(find "$work/shots" -name 'shot_*.png' |
        sed 's/.*shot_\([0-9]*\)\.png$/\1/' | sort -n)
    local count=${#frames[@]}
    if [ "$count" -eq 0 ]; then
        echo 0
        return
    fi
    local frame
    for frame in "${frames[@]:0:count-1}"; do
        rm -f "$work/shots/shot_$frame.png"
    done
    echo "${frames[count - 1]}"
}
# Waits until the viewer has drawn two frames after now, and the screenshot after them. A frame
# polls the model file, then draws, then writes its screenshot: when frame M is the newest
# written, frame M + 1 may have read the file before the caller's write, but frame M + 2 began
# after it; the first screenshot from then on is frame M + every.
settled_frame=0
wait_two_frames() {
    local newest
    newest=$(newest_frame)
    settled_frame=$((newest + every))
    wait_for "$1" test -e "$work/shots/shot_$settled_frame.png"
}
wait_two_frames "the viewer draws the model"

RANDOM=$seed
echo "corruptions from seed $seed"
tokens=('(' ')' '{' '}' '[' ']' ';' ',' '=' '--' '"' '/' '^' '&' '|' '\' 'while' 'loop'
    'endloop' 'if' 'then' 'else' 'endif' 'array v[1000000000];' '1e39' '0' '-' 'x[0]'
    'hfSphere(' 'my_model' 'a[' $'\r' $'\n' $'\t' '((((((((((' 'my_model(x[3], a[1]) {')
# A random byte (1 to 255: bash strings cannot hold NUL) into `byte`.
random_byte() {
    printf -v byte "\\$(printf '%03o' $((1 + RANDOM % 255)))"
}
# One random edit of `text`.
corrupt() {
    local length=${#text} at span piece byte
    at=$((length > 0 ? RANDOM % (length + 1) : 0))
    case $((RANDOM % 6)) in
    0) # flip a byte
        random_byte
        text=${text:0:at}$byte${text:at+1}
        ;;
    1) # delete up to 20 bytes
        span=$((1 + RANDOM % 20))
        text=${text:0:at}${text:at+span}
        ;;
    2) # truncate
        text=${text:0:at}
        ;;
    3) # insert up to 8 random bytes
        piece=""
        for ((span = 1 + RANDOM % 8; span > 0; span--)); do
            random_byte
            piece+=$byte
        done
        text=${text:0:at}$piece${text:at}
        ;;
    4) # insert a HyperFun token or fragment
        text=${text:0:at}${tokens[RANDOM % ${#tokens[@]}]}${text:at}
        ;;
    5) # duplicate a chunk of up to 40 bytes somewhere else
        piece=${text:RANDOM % (length + 1):1 + RANDOM % 40}
        text=${text:0:at}$piece${text:at}
        ;;
    esac
}
wait_quietly=yes
for ((version = 1; version <= versions; version++)); do
    text=$original
    for ((edits = 1 + RANDOM % 3; edits > 0; edits--)); do
        corrupt
    done
    if ((version % 2 == 0)); then
        printf '%s' "$text" > "$live"
    else
        printf '%s' "$text" > "$work/live.tmp" && mv "$work/live.tmp" "$live"
    fi
    wait_two_frames "the viewer draws after corruption $version" || break
done
wait_quietly=no
check "the viewer is still running after $versions corruptions" kill -0 "$viewer_pid"
reported=$(grep -Ec "^hfsketch view: frame [0-9]+: ($live has errors; still showing the last good model|reloaded $live)$" "$work/view.err")
echo "the viewer reported $reported versions ($(grep -c ' has errors; ' "$work/view.err") with errors)"
# A version the same size as the last, written in place within the file system's time stamp
# granularity, is not seen as a change, so not every write need be reported.
check "the viewer read most of the corruptions" test "$reported" -ge $((versions / 2))

cp "$models/torus.hf" "$work/live.tmp" && mv "$work/live.tmp" "$live"
if wait_two_frames "the viewer draws after the good model is saved"; then
    check "the viewer shows the good model" "$image_compare" "$work/shots/shot_$settled_frame.png" \
        "$work/good.png" 64 0.005 "$diffs/garbage_good"
    check "the last event is the reload of the good model" \
        test "$(grep '^hfsketch view: frame ' "$work/view.err" | tail -n 1 | sed 's/^[^:]*: [^:]*: //')" = "reloaded $live"
fi
kill -TERM "$viewer_pid"
wait "$viewer_pid"
status=$?
viewer_pid=""
check "the viewer exits 0 on SIGTERM" test "$status" -eq 0
if [ "$failures" -gt 0 ]; then
    echo "--- the viewer's standard error (last 40 lines)"
    tail -n 40 "$work/view.err"
fi
finish_checks "the viewer survived $versions garbage edits"
