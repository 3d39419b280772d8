#!/usr/bin/env bash
# End-to-end checks of `hfsketch render`: the PNG, --svg and --stats outputs, and for every bad
# input a non-zero exit, a one-line reason and no file written (an existing output untouched).
# Usage: hfsketch_cli_test.sh HFSKETCH MODELS_DIR
set -u
hfsketch=$1
models=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() { # description, then a command that must succeed
    local what=$1
    shift
    if "$@"; then
        echo "ok: $what"
    else
        echo "FAILED: $what"
        failures=$((failures + 1))
    fi
}
# Width and height from a PNG's IHDR chunk ("W H"); nothing when the file is not a PNG.
png_size() {
    [ "$(od -An -tx1 -N8 "$1" | tr -d ' \n')" = "89504e470d0a1a0a" ] || return 1
    local bytes
    read -r -a bytes <<<"$(od -An -tu1 -j16 -N8 "$1")"
    echo "$(((bytes[0] << 24) | (bytes[1] << 16) | (bytes[2] << 8) | bytes[3])) $(((bytes[4] << 24) | (bytes[5] << 16) | (bytes[6] << 8) | bytes[7]))"
}
lines() { wc -l < "$1" | tr -d ' '; }
sphere=$models/sphere.hf

# A picture, its SVG and its counters.
"$hfsketch" render "$sphere" -o "$work/render.png" --size 80x60 --svg "$work/render.svg" \
    --stats 2> "$work/stats.err"
check "render exits 0" test $? -eq 0
check "render.png is an 80x60 PNG" test "$(png_size "$work/render.png")" = "80 60"
check "--svg writes an SVG with strokes and the outline" \
    grep -q '<svg xmlns="http://www.w3.org/2000/svg" width="80" height="60" viewBox="0 0 80 60">' \
    "$work/render.svg"
check "the SVG has stroke lines" grep -q '<line x1=' "$work/render.svg"
check "the SVG has the outline" grep -q '<polyline stroke="black" points=' "$work/render.svg"
check "--stats prints one line" test "$(lines "$work/stats.err")" -eq 1
check "--stats prints a JSON object with the counters" grep -Eq \
    '^\{"backend":"gpu","pixels":4800,"hits":[0-9]+,"mean_steps":[0-9.]+,"max_steps":[0-9]+,"field_evaluations":[0-9]+,"ms":\{"context":[0-9.]+,"shaders":[0-9.]+,"megapixels":[0-9.]+,"pixels":[0-9.]+,"strokes":[0-9.]+,"lines":[0-9.]+,"composite":[0-9.]+,"readback":[0-9.]+,"outlines":[0-9.]+\}\}$' \
    "$work/stats.err"
for style in shaded silhouette dither8 dither4 random; do
    "$hfsketch" render "$sphere" -o "$work/$style.png" --style "$style" --size 40x40 2> "$work/$style.err"
    check "--style $style writes a 40x40 PNG" test "$(png_size "$work/$style.png")" = "40 40"
done
"$hfsketch" render "$sphere" -o "$work/cpu.png" --backend cpu --size 32x32 --view 30,20 \
    --perspective 40 --lipschitz 10 -a 1 --bbox 6 --light 1,2,3 --sub-light none --seed 7 \
    --threshold 0.3 --variation 5 --stroke-length 6 2> "$work/cpu.err"
check "--backend cpu with every option writes a PNG" test "$(png_size "$work/cpu.png")" = "32 32"
"$hfsketch" render "$sphere" -o "$work/osmesa.png" --gl osmesa --size 32x24 2> "$work/osmesa.err"
check "--gl osmesa writes a PNG" test "$(png_size "$work/osmesa.png")" = "32 24"
"$hfsketch" render "$sphere" -o "$work/turn.png" --svg "$work/turn.svg" --size 24x24 \
    --turntable 3 --crosshatch --stroke-anchor surface 2> "$work/turn.err"
check "--turntable 3 exits 0" test $? -eq 0
for frame in 00 01 02; do
    check "--turntable 3 writes frame $frame" test "$(png_size "$work/turn_$frame.png")" = "24 24"
    check "--turntable 3 writes the SVG of frame $frame" test -s "$work/turn_$frame.svg"
done
check "--turntable writes no unnumbered picture" test ! -e "$work/turn.png"
"$hfsketch" render --help > "$work/help.txt"
for option in --style --size --bbox --threshold --light --sub-light --variation --seed \
    --lipschitz -a --object --view --perspective --backend --gl --stroke-length --svg --stats \
    --lines --line-width --crease-angle --stroke-direction --stroke-anchor --crosshatch \
    --turntable; do
    check "--help describes $option" grep -q -- "$option" "$work/help.txt"
done
check "--help names the styles" grep -q "dither4" "$work/help.txt"

# Bad input: status, one line naming the problem, and the existing output left as it was.
printf 'old picture' > "$work/keep.png"
run_with=() # a command prefix for the next expect_failure (env VAR=value)
expect_failure() { # description, status, message (grep -E), then the arguments of render
    local what=$1 status=$2 message=$3
    shift 3
    "${run_with[@]}" "$hfsketch" render "$@" > "$work/out.txt" 2> "$work/err.txt"
    local got=$?
    check "$what exits $status" test "$got" -eq "$status"
    check "$what prints one line" test "$(lines "$work/err.txt")" -eq 1
    check "$what says why" grep -Eq -- "$message" "$work/err.txt"
    check "$what leaves the output untouched" test "$(cat "$work/keep.png")" = "old picture"
    check "$what writes no SVG" test ! -e "$work/new.svg"
    check "$what leaves no temporary" test -z "$(find "$work" -name '.*.tmp-*')"
}
expect_failure "an unknown style" 2 \
    "^hfsketch render: unknown --style 'crayon' \(one of shaded, silhouette, dither8, dither4, random, strokes\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --style crayon
expect_failure "size 0" 2 \
    "^hfsketch render: bad --size '0x600': the image size 0x600 is too small: width and height must be at least 1$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --size 0x600
expect_failure "size 100000x100000" 2 \
    "^hfsketch render: bad --size '100000x100000': the image size 100000x100000 is too large: at most 16384 pixels per side$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --size 100000x100000
expect_failure "a malformed size" 2 "^hfsketch render: bad --size 'big': expected WIDTHxHEIGHT" \
    "$sphere" -o "$work/keep.png" --size big
expect_failure "unknown lines" 2 \
    "^hfsketch render: unknown --lines 'thick' \(one of paper, contour\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --lines thick
expect_failure "a line width of 0" 2 \
    "^hfsketch render: bad --line-width: expected a number of pixels from 1 to 16$" \
    "$sphere" -o "$work/keep.png" --line-width 0
expect_failure "a crease angle over 180" 2 \
    "^hfsketch render: bad --crease-angle: expected a number of degrees from 0 to 180$" \
    "$sphere" -o "$work/keep.png" --crease-angle 190
expect_failure "an unknown stroke direction" 2 \
    "^hfsketch render: unknown --stroke-direction 'up' \(paper or form\)$" \
    "$sphere" -o "$work/keep.png" --stroke-direction up
expect_failure "a negative turntable" 2 \
    "^hfsketch render: bad --turntable: expected 1 to 1000 frames$" \
    "$sphere" -o "$work/keep.png" --turntable -1
expect_failure "a bad light" 2 "^hfsketch render: bad --light '1,2': expected X,Y,Z$" \
    "$sphere" -o "$work/keep.png" --light 1,2
expect_failure "an unknown option" 2 "^hfsketch: .*--bogus" "$sphere" -o "$work/keep.png" --bogus
expect_failure "a missing model" 2 "^hfsketch render: cannot open model file" \
    "$work/missing.hf" -o "$work/keep.png" --svg "$work/new.svg"
expect_failure "an output folder that does not exist" 1 \
    "^hfsketch render: cannot write '$work/no/such/out.png': the folder '$work/no/such' does not exist$" \
    "$sphere" -o "$work/no/such/out.png" --svg "$work/new.svg"
expect_failure "an SVG folder that does not exist" 1 \
    "^hfsketch render: cannot write '$work/none/x.svg'" \
    "$sphere" -o "$work/keep.png" --svg "$work/none/x.svg"
# libglvnd pointed at no EGL vendor: no EGL display can be made.
run_with=(env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json)
expect_failure "no GL available" 1 "^hfsketch render: no GL context available: " \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --size 16x16 --gl egl
run_with=()
printf 'm(x[3], a[1]) {\n  m = hfSphere(x);\n}\n' > "$work/bad.hf"
"$hfsketch" render "$work/bad.hf" -o "$work/keep.png" --svg "$work/new.svg" 2> "$work/bad.err"
check "a model error exits 1" test $? -eq 1
check "the diagnostic names file, line and column" \
    grep -qx "$work/bad.hf:2:7: error: hfSphere takes 3 arguments but 1 were given" "$work/bad.err"
check "a model error leaves the output untouched" test "$(cat "$work/keep.png")" = "old picture"
check "a model error writes no SVG" test ! -e "$work/new.svg"
"$hfsketch" render "$sphere" -o /dev/full --size 16x16 2> "$work/full.err"
check "writing to /dev/full exits 1" test $? -eq 1
check "writing to /dev/full says why" \
    grep -qx "hfsketch render: cannot write '/dev/full': No space left on device" "$work/full.err"
check "/dev/full is still a device" test -c /dev/full

if [ "$failures" -gt 0 ]; then
    echo "$failures check(s) failed"
    exit 1
fi
echo "all hfsketch command checks passed"
