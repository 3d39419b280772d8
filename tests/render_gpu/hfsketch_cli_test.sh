#!/usr/bin/env bash
# End-to-end checks of `hfsketch render`: the PNG, --svg and --stats outputs, and for every bad
# input a non-zero exit, a one-line reason and no file written (an existing output untouched).
# Usage: hfsketch_cli_test.sh HFSKETCH MODELS_DIR
set -u
hfsketch=$1
models=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=tests/check.sh
source "$(dirname "${BASH_SOURCE[0]}")/../check.sh"
# Width and height from a PNG's IHDR chunk ("W H"); nothing when the file is not a PNG.
png_size() {
    [ "$(od -An -tx1 -N8 "$1" | tr -d ' \n')" = "89504e470d0a1a0a" ] || return 1
    local bytes
    read -r -a bytes <<<"$(od -An -tu1 -j16 -N8 "$1")"
    echo "$(((bytes[0] << 24) | (bytes[1] << 16) | (bytes[2] << 8) | bytes[3])) $(((bytes[4] << 24) | (bytes[5] << 16) | (bytes[6] << 8) | bytes[7]))"
}
lines() { wc -l < "$1" | tr -d ' '; }
# A PNG's colour type (IHDR): 0 grey, 2 RGB.
png_colour_type() { od -An -tu1 -j25 -N1 "$1" | tr -d ' '; }
sphere=$models/sphere.hf
coloured=$(dirname "${BASH_SOURCE[0]}")/../attributes/coloured_toy.hf

# A picture, its SVG and its counters.
"$hfsketch" render "$sphere" -o "$work/render.png" --size 80x60 --svg "$work/render.svg" \
    --stats 2> "$work/stats.err"
check "render exits 0" test $? -eq 0
check "render.png is an 80x60 PNG" test "$(png_size "$work/render.png")" = "80 60"
check "--svg writes an SVG with strokes and the lines" \
    grep -q '<svg xmlns="http://www.w3.org/2000/svg" width="80" height="60" viewBox="0 0 80 60">' \
    "$work/render.svg"
check "the SVG has stroke lines" grep -q '<line x1=' "$work/render.svg"
check "the SVG has the lines as pen paths" grep -qE '<polyline stroke-width="[0-9.]+" points=' \
    "$work/render.svg"
check "--stats prints one line" test "$(lines "$work/stats.err")" -eq 1
check "--stats prints a JSON object with the counters" grep -Eq \
    '^\{"backend":"gpu","pixels":4800,"hits":[0-9]+,"mean_steps":[0-9.]+,"max_steps":[0-9]+,"field_evaluations":[0-9]+,"interval_evaluations":[0-9]+,"cut_short":0,"pixel_draws":1,"tiles":1,"evaluation":"glsl","peak_rss_mib":[0-9.]+,"ms":\{"context":[0-9.]+,"shaders":[0-9.]+,"tiles":[0-9.]+,"megapixels":[0-9.]+,"pixels":[0-9.]+,"strokes":[0-9.]+,"lines":[0-9.]+,"composite":[0-9.]+,"readback":[0-9.]+,"outlines":[0-9.]+\},"gl":\{"backend":"EGL, [^"]+","vendor":"[^"]+","renderer":"[^"]+","version":"[0-9]\.[0-9][^"]*"\}\}$' \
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
check "a model without s gives a grey PNG" test "$(png_colour_type "$work/render.png")" = 0

# A model with s (its colours): an RGB PNG, GPU and CPU, tiled or not.
"$hfsketch" render "$coloured" -o "$work/colour.png" --size 60x50 2> "$work/colour.err"
check "a model with s gives an RGB PNG" test "$(png_colour_type "$work/colour.png")" = 2
check "its PNG has the size asked for" test "$(png_size "$work/colour.png")" = "60 50"
"$hfsketch" render "$coloured" -o "$work/colour_tiles.png" --size 60x50 --tile-size 16 \
    2> "$work/colour_tiles.err"
check "a tiled render of it is the same PNG" cmp -s "$work/colour.png" "$work/colour_tiles.png"
"$hfsketch" render "$coloured" -o "$work/colour_cpu.png" --size 60x50 --backend cpu \
    2> "$work/colour_cpu.err"
check "--backend cpu gives it an RGB PNG too" test "$(png_colour_type "$work/colour_cpu.png")" = 2
# The colour stroke styles: an RGB PNG on both back ends and in a turntable, their SVG strokes in
# colour (a brush's as filled polygons).
for style in colour-pencil brush; do
    for backend in gpu cpu; do
        "$hfsketch" render "$sphere" -o "$work/$style-$backend.png" --style "$style" \
            --backend "$backend" --size 40x40 --svg "$work/$style-$backend.svg" \
            2> "$work/$style-$backend.err"
        check "--style $style --backend $backend writes a 40x40 RGB PNG" \
            test "$(png_size "$work/$style-$backend.png") $(png_colour_type "$work/$style-$backend.png")" = "40 40 2"
    done
    "$hfsketch" render "$sphere" -o "$work/$style-turn.png" --style "$style" --size 24x24 \
        --turntable 2 2> "$work/$style-turn.err"
    for frame in 00 01; do
        check "--style $style --turntable 2 writes RGB frame $frame" \
            test "$(png_colour_type "$work/$style-turn_$frame.png")" = 2
    done
done
check "colour-pencil's SVG strokes are coloured lines" \
    grep -Eq '<line x1=[^>]+ stroke="rgb\(([0-9]+),([0-9]+),([0-9]+)\)"' "$work/colour-pencil-gpu.svg"
check "brush's SVG strokes are filled polygons" \
    grep -Eq '<polygon stroke="none" fill="rgb\([0-9]+,[0-9]+,[0-9]+\)" points=' "$work/brush-cpu.svg"

# --style watercolour: an RGB PNG on the GPU and the CPU, a turntable of them, and an SVG that
# embeds the picture.
for backend in gpu cpu; do
    "$hfsketch" render "$sphere" -o "$work/wash_$backend.png" --style watercolour --size 40x30 \
        --backend "$backend" 2> "$work/wash_$backend.err"
    check "--style watercolour --backend $backend writes an RGB PNG" \
        test "$(png_colour_type "$work/wash_$backend.png")" = 2
    check "its PNG has the size asked for ($backend)" \
        test "$(png_size "$work/wash_$backend.png")" = "40 30"
done
"$hfsketch" render "$sphere" -o "$work/wash_turn.png" --style watercolour --size 40x30 \
    --turntable 2 --svg "$work/wash_turn.svg" 2> "$work/wash_turn.err"
check "--style watercolour --turntable 2 exits 0" test $? -eq 0
for frame in 00 01; do
    check "turntable frame $frame is an RGB PNG" \
        test "$(png_colour_type "$work/wash_turn_$frame.png")" = 2
    check "turntable frame $frame has an SVG with the picture embedded" \
        grep -q '<image xmlns:xlink="http://www.w3.org/1999/xlink" width="40" height="30" xlink:href="data:image/png;base64,' \
        "$work/wash_turn_$frame.svg"
done

# The EGL devices. On this project's test machines EGL offers Mesa's software device (llvmpipe)
# and no hardware, so the default order (hardware devices, the surfaceless platform, the default
# display, software devices) falls through to llvmpipe without a warning.
"$hfsketch" render --gl-device list > "$work/devices.txt" 2> "$work/devices.err"
check "--gl-device list exits 0" test $? -eq 0
check "--gl-device list prints nothing on stderr" test ! -s "$work/devices.err"
check "--gl-device list prints a line per device" test "$(lines "$work/devices.txt")" -ge 1
check "each device line names index, kind, DRM node and GL" test -z "$(grep -Ev \
    '^device [0-9]+: (hardware|software), [^;]+; (GL: [^,]+, .+, OpenGL [0-9]\.[0-9].*|no OpenGL 4\.5 core context \(.+\))$' \
    "$work/devices.txt")"
check "--gl-device list shows Mesa's software device, llvmpipe" grep -Eq \
    '^device [0-9]+: software, no DRM node; GL: Mesa[^,]*, llvmpipe \(LLVM [^)]+\), OpenGL 4\.[0-9] \(Core Profile\) Mesa ' \
    "$work/devices.txt"
"$hfsketch" bench --gl-device list > "$work/bench_devices.txt" 2> "$work/bench_devices.err"
check "hfsketch bench --gl-device list lists the same devices" \
    cmp -s "$work/devices.txt" "$work/bench_devices.txt"
software_device=$(sed -nE 's/^device ([0-9]+): software.*/\1/p' "$work/devices.txt" | head -n 1)
"$hfsketch" render "$sphere" -o "$work/device.png" --size 24x24 --gl-device "$software_device" \
    --verbose 2> "$work/device.err"
check "--gl-device $software_device writes a PNG" test "$(png_size "$work/device.png")" = "24 24"
check "--verbose names the device and its GL" grep -Eqx \
    "hfsketch render: EGL, device platform \(device $software_device\): Mesa[^,]*, llvmpipe \(LLVM [^)]+\), OpenGL 4\.[0-9] \(Core Profile\) Mesa .+" \
    "$work/device.err"
check "a chosen software device is no fall back: no warning" test "$(lines "$work/device.err")" -eq 1
"$hfsketch" render "$sphere" -o "$work/default.png" --size 24x24 --verbose 2> "$work/default.err"
check "the default order renders (software fall back)" test "$(png_size "$work/default.png")" = "24 24"
check "--verbose names the GL of the default order" grep -Eqx \
    'hfsketch render: EGL, [a-z]+ [a-z]+( \(device [0-9]+\))?: [^,]+, .+, OpenGL [0-9]\.[0-9].*' \
    "$work/default.err"
if grep -q '^device [0-9]*: hardware' "$work/devices.txt"; then
    echo "EGL offers a hardware device here: the no-warning check is skipped"
else
    check "no hardware device: no fall-back warning" test "$(lines "$work/default.err")" -eq 1
fi
"$hfsketch" render "$sphere" -o "$work/cpu_verbose.png" --size 8x8 --backend cpu --verbose \
    2> "$work/cpu_verbose.err"
check "--verbose on the cpu says there is no GL" \
    test "$(cat "$work/cpu_verbose.err")" = "hfsketch render: the CPU reference, no GL"
# --backend auto (the default): 6,000 statements make over 256 KiB of GLSL, which a software
# rasteriser would compile for minutes: the cpu draws it there, the gpu elsewhere.
large=$work/large.hf
# shellcheck source=tests/large_model.sh
source "$(dirname "${BASH_SOURCE[0]}")/../large_model.sh"
write_large_model "$large"
"$hfsketch" render "$large" -o "$work/large.png" --size 16x16 --stats --verbose \
    2> "$work/large.err"
check "a 6,000-statement model renders with --backend auto" \
    test "$(png_size "$work/large.png")" = "16 16"
if grep -q 'llvmpipe\|softpipe' "$work/default.err"; then
    check "on a software rasteriser it is drawn on the cpu" grep -q '^{"backend":"cpu"' \
        "$work/large.err"
    check "--verbose says why" grep -Eq \
        "^hfsketch render: --backend auto: the cpu: the model's GLSL is [0-9]+ KiB, which llvmpipe .* would take minutes to compile \(--backend gpu to insist\)$" \
        "$work/large.err"
else
    check "on a hardware GL it is drawn on the gpu" grep -q '^{"backend":"gpu"' "$work/large.err"
fi
"$hfsketch" render "$large" -o "$work/large_tree.png" --size 16x16 --eval tree --stats \
    2> "$work/large_tree.err"
check "--eval tree with --backend auto draws on the cpu" grep -q '^{"backend":"cpu"' \
    "$work/large_tree.err"
"$hfsketch" render "$sphere" -o "$work/turn.png" --svg "$work/turn.svg" --size 24x24 \
    --turntable 3 --crosshatch --stroke-anchor surface 2> "$work/turn.err"
check "--turntable 3 exits 0" test $? -eq 0
for frame in 00 01 02; do
    check "--turntable 3 writes frame $frame" test "$(png_size "$work/turn_$frame.png")" = "24 24"
    check "--turntable 3 writes the SVG of frame $frame" test -s "$work/turn_$frame.svg"
done
check "--turntable writes no unnumbered picture" test ! -e "$work/turn.png"
check "--turntable into a file (no terminal) shows no progress" \
    test -z "$(grep 'frames' "$work/turn.err")"
# --frames: a part of a turntable has the whole run's file names and bytes (the cube, which
# looks different from each side).
mkdir "$work/whole" "$work/part"
cube=$models/cube.hf
"$hfsketch" render "$cube" -o "$work/whole/t.png" --svg "$work/whole/t.svg" --size 64x64 \
    --turntable 6 --view 20,10 2> "$work/whole.err"
check "--turntable 6 exits 0" test $? -eq 0
"$hfsketch" render "$cube" -o "$work/part/t.png" --svg "$work/part/t.svg" --size 64x64 \
    --turntable 6 --view 20,10 --frames 2-4 2> "$work/part.err"
check "--turntable 6 --frames 2-4 exits 0" test $? -eq 0
check "--frames 2-4 writes frames 2, 3 and 4 alone" \
    test "$(cd "$work/part" && echo *)" = "t_02.png t_02.svg t_03.png t_03.svg t_04.png t_04.svg"
for frame in 02 03 04; do
    check "--frames 2-4: frame $frame is the whole run's, byte for byte" \
        cmp -s "$work/whole/t_$frame.png" "$work/part/t_$frame.png"
    check "--frames 2-4: the SVG of frame $frame is the whole run's" \
        cmp -s "$work/whole/t_$frame.svg" "$work/part/t_$frame.svg"
done
differ() { ! cmp -s "$1" "$2"; }
check "frames 1 and 2 differ (the check above can fail)" \
    differ "$work/whole/t_01.png" "$work/whole/t_02.png"
# On a terminal (script(1) gives the run one) a turntable shows its progress, rewritten with
# '\r'; --quiet turns it off.
if command -v script > /dev/null; then
    script -qec "'$hfsketch' render '$sphere' -o '$work/tty.png' --size 16x16 --turntable 2" \
        "$work/tty.log" > /dev/null
    check "on a terminal a turntable shows frames done" grep -q '1/2 frames, ' "$work/tty.log"
    check "on a terminal the progress line is rewritten with a carriage return" \
        grep -q $'\r' "$work/tty.log"
    check "on a terminal the progress line ends with the total" \
        grep -Eq 'hfsketch render: 2/2 frames in [0-9.]+ s' "$work/tty.log"
    script -qec "'$hfsketch' render '$sphere' -o '$work/tty.png' --size 16x16 --turntable 2 --quiet" \
        "$work/quiet.log" > /dev/null
    check "--quiet shows no progress on a terminal" test -z "$(grep 'frames' "$work/quiet.log")"
else
    echo "script not found (util-linux): the terminal progress checks are skipped"
fi
# Tiles (--tile-size): the same picture for every tile size, PNG and SVG byte for byte, with
# the same counters; tile sides that cut through blocks and strokes.
counters() { sed -E 's/,"pixel_draws".*//' "$1"; }
chair=$models/chair.hf
"$hfsketch" render "$chair" -o "$work/whole.png" --svg "$work/whole.svg" --size 203x157 \
    --stats 2> "$work/whole.err"
for tile in 16 37 100; do
    "$hfsketch" render "$chair" -o "$work/tiled_$tile.png" --svg "$work/tiled_$tile.svg" \
        --size 203x157 --tile-size "$tile" --stats 2> "$work/tiled_$tile.err"
    check "--tile-size $tile exits 0" test $? -eq 0
    check "--tile-size $tile: the PNG is the whole picture's, byte for byte" \
        cmp -s "$work/tiled_$tile.png" "$work/whole.png"
    check "--tile-size $tile: the SVG is the whole picture's" \
        cmp -s "$work/tiled_$tile.svg" "$work/whole.svg"
    check "--tile-size $tile: the counters are the whole picture's" \
        test "$(counters "$work/tiled_$tile.err")" = "$(counters "$work/whole.err")"
done
check "--tile-size 37 draws 6 x 5 tiles" grep -q '"tiles":30,' "$work/tiled_37.err"
"$hfsketch" render "$chair" -o "$work/cpu_whole.png" --svg "$work/cpu_whole.svg" --size 120x90 \
    --backend cpu
"$hfsketch" render "$chair" -o "$work/cpu_tiled.png" --svg "$work/cpu_tiled.svg" --size 120x90 \
    --backend cpu --tile-size 37
check "--backend cpu --tile-size 37: the PNG is the whole picture's" \
    cmp -s "$work/cpu_tiled.png" "$work/cpu_whole.png"
check "--backend cpu --tile-size 37: the SVG is the whole picture's" \
    cmp -s "$work/cpu_tiled.svg" "$work/cpu_whole.svg"

"$hfsketch" render "$chair" -o "$work/seed.png" --size 203x157 --tile-size 37 --seed 2
check "another seed gives another picture (the checks above can fail)" \
    test "$(cmp -s "$work/seed.png" "$work/whole.png"; echo $?)" -eq 1
# A tile too large for the memory there is: a plain reason, exit 1, no file. (Not under
# AddressSanitizer, which cannot start below such a limit of address space.)
if (ulimit -v 700000 && "$hfsketch" --version > /dev/null 2>&1); then
    (ulimit -v 700000 && exec "$hfsketch" render "$sphere" --size 8192x8192 --tile-size 4096 \
        -o "$work/memory.png" 2> "$work/memory.err")
    check "a tile that cannot get its memory exits 1" test $? -eq 1
    check "a tile that cannot get its memory says so in one line" \
        test "$(lines "$work/memory.err")" -eq 1
    check "a tile that cannot get its memory names the cause and the way out" grep -Eq \
        '^hfsketch render: cannot make the 4112x4112 render targets: .*GL_OUT_OF_MEMORY \(not enough memory: a smaller --tile-size needs less\)$' \
        "$work/memory.err"
    check "a tile that cannot get its memory leaves no file" \
        test -z "$(find "$work" -name 'memory.png' -o -name '.memory.png.tmp-*')"
else
    echo "the memory check is skipped: hfsketch does not start under ulimit -v (a sanitizer build)"
fi
# The largest size, which GL (llvmpipe too) must allow.
"$hfsketch" render "$sphere" -o "$work/widest.png" --style shaded --size 16384x1 \
    2> "$work/widest.err"
check "--size 16384x1 writes a PNG" test "$(png_size "$work/widest.png")" = "16384 1"
"$hfsketch" render --help > "$work/help.txt"
for option in --style --size --bbox --threshold --light --sub-light --variation --seed \
    --marching --lipschitz -a --object --view --perspective --backend --gl --stroke-length --svg \
    --stats --lines --line-width --crease-angle --stroke-direction --stroke-anchor --crosshatch \
    --turntable --frames --quiet --gl-device --verbose --eval; do
    check "--help describes $option" grep -q -- "$option" "$work/help.txt"
done
check "--help names the styles" grep -q "dither4" "$work/help.txt"
check "--help names the marching methods" grep -q "dense" "$work/help.txt"
"$hfsketch" render "$sphere" -o "$work/dense.png" --backend cpu --size 24x24 --marching dense \
    2> "$work/dense.err"
check "--marching dense writes a PNG" test "$(png_size "$work/dense.png")" = "24 24"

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
    "^hfsketch render: unknown --style 'crayon' \(one of shaded, silhouette, dither8, dither4, random, strokes, colour-pencil, watercolour, brush\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --style crayon
expect_failure "an unknown marching" 2 \
    "^hfsketch render: unknown --marching 'sphere' \(one of interval, lipschitz, dense\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --marching sphere
expect_failure "--marching lipschitz without L" 2 \
    "^hfsketch render: --marching lipschitz needs --lipschitz L$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --marching lipschitz
expect_failure "--lipschitz with another marching" 2 \
    "^hfsketch render: --lipschitz needs --marching lipschitz \(or no --marching\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --marching dense --lipschitz 3
expect_failure "size 0" 2 \
    "^hfsketch render: bad --size '0x600': the image size 0x600 is too small: width and height must be at least 1$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --size 0x600
expect_failure "size 100000x100000" 2 \
    "^hfsketch render: bad --size '100000x100000': the image size 100000x100000 is too large: at most 16384 pixels per side$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --size 100000x100000
expect_failure "a tile size below 16" 2 \
    "^hfsketch render: bad --tile-size: expected at least 16 pixels$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --tile-size 8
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
# Bad --frames: a sentence, exit 2, and no frame written.
expect_frames_failure() { # description, message (grep -E), then the arguments after the model
    local what=$1 message=$2
    shift 2
    expect_failure "$what" 2 "$message" "$sphere" -o "$work/keep.png" --svg "$work/new.svg" "$@"
    check "$what writes no frame" test -z "$(find "$work" -maxdepth 1 -name 'keep_*')"
}
expect_frames_failure "--frames after the last frame" \
    "^hfsketch render: bad --frames '2-6': --turntable 6 has frames 0 to 5$" --turntable 6 --frames 2-6
expect_frames_failure "--frames backwards" \
    "^hfsketch render: bad --frames '4-2': the first frame comes after the last$" \
    --turntable 6 --frames 4-2
expect_frames_failure "--frames garbage" \
    "^hfsketch render: bad --frames 'two': expected FIRST-LAST, frame numbers counted from 0 as in the file names \(e.g. 0-9\)$" \
    --turntable 6 --frames two
expect_frames_failure "--frames without --turntable" \
    "^hfsketch render: --frames needs --turntable N \(it picks frames of a turntable\)$" --frames 0-1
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
expect_failure "--gl-device with no EGL devices to list" 2 \
    "^hfsketch render: bad --gl-device '0': cannot list EGL devices: EGL_EXT_platform_device is not supported$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --gl-device 0
run_with=()
device_count=$(lines "$work/devices.txt")
offered="devices 0 to $((device_count - 1))"
[ "$device_count" -eq 1 ] && offered="device 0"
expect_failure "a --gl-device EGL does not offer" 2 \
    "^hfsketch render: bad --gl-device '$device_count': there is no EGL device $device_count \(EGL offers $offered\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --gl-device "$device_count"
expect_failure "a --gl-device that is no number" 2 \
    "^hfsketch render: bad --gl-device 'gpu': expected list or a device number$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --gl-device gpu
expect_failure "--gl-device with --gl osmesa" 2 "^hfsketch render: --gl-device needs --gl egl$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --gl osmesa --gl-device 0
expect_failure "no model" 2 "^hfsketch render: a model file is required \(or --gl-device list\)$" \
    -o "$work/keep.png" --svg "$work/new.svg"
expect_failure "no -o" 2 "^hfsketch render: -o OUT.png is required \(or --gl-device list\)$" \
    "$sphere" --svg "$work/new.svg"
expect_failure "an empty --bbox" 2 \
    "^hfsketch render: bad --bbox '0': the bounding box is empty or inverted along x$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --bbox 0
expect_failure "an inverted --bbox" 2 \
    "^hfsketch render: bad --bbox '-1,-1,1,1,-2,2': the bounding box is empty or inverted along y$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --bbox -1,-1,1,1,-2,2
expect_failure "a --bbox beyond single precision" 2 \
    "^hfsketch render: bad --bbox '1e300': the bounding box coordinate -1e\+300 is beyond \+-1e15 \(the GPU computes in single precision\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --bbox 1e300
expect_failure "a --bbox too thin for single precision" 2 \
    "^hfsketch render: bad --bbox '1e-16': the bounding box is too thin along x \(2e-16\): single precision needs a side of at least 1e-15 and at least 1e-6 of the largest coordinate$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --bbox 1e-16
expect_failure "a size one over the limit" 2 \
    "^hfsketch render: bad --size '16385x8': the image size 16385x8 is too large: at most 16384 pixels per side$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --size 16385x8
# A model whose bbox comment is inverted: a warning at the comment with the source line and a
# caret, and the model renders in the default box (a comment never makes a model fail).
printf -- '-- bbox: 2,1\nm(x[3], a[1]) {\n  m = 1 - x[1] * x[1] - x[2] * x[2] - x[3] * x[3];\n}\n' \
    > "$work/inverted.hf"
"$hfsketch" render "$work/inverted.hf" -o "$work/inverted.png" --size 32x24 \
    2> "$work/inverted.err"
check "an inverted bbox comment still renders (exit 0)" test $? -eq 0
check "an inverted bbox comment is a warning at the comment" test "$(head -n 3 "$work/inverted.err")" = \
    "$work/inverted.hf:1:1: warning: '-- bbox:' comment ignored: the bounding box is empty or inverted along x
  -- bbox: 2,1
  ^"
check "an inverted bbox comment does not stop the picture" test -s "$work/inverted.png"

# Fields with no value or infinite values render, on both back ends: a field that fails
# everywhere (sqrt of a negative number) and one that is -inf everywhere are the background,
# exactly as an empty model; +inf everywhere fills the box (its front face, a cut hit).
field_model() { # name, expression of m
    printf -- '-- bbox: 2\nm(x[3], a[1]) {\n  m = %s;\n}\n' "$2" > "$work/$1.hf"
}
field_model empty "-1"
field_model no_value "sqrt(-1 - x[1] * x[1])"
field_model minus_inf "-exp(1000) + x[1]"
field_model plus_inf "exp(1000) + x[1]"
field_model cube "1"
for backend in gpu cpu; do
    for name in empty no_value minus_inf plus_inf cube; do
        "$hfsketch" render "$work/$name.hf" -o "$work/$name.$backend.png" --size 24x16 \
            --style shaded --backend "$backend" --stats 2> "$work/$name.$backend.err"
        check "$name renders on the $backend (exit 0)" test $? -eq 0
    done
    check "a field with no value renders as the background ($backend)" \
        cmp -s "$work/no_value.$backend.png" "$work/empty.$backend.png"
    check "a field with no value hits nothing ($backend)" \
        grep -q '"hits":0,' "$work/no_value.$backend.err"
    check "a field of -inf renders as the background ($backend)" \
        cmp -s "$work/minus_inf.$backend.png" "$work/empty.$backend.png"
    check "a field of +inf fills the box as a constant 1 does ($backend)" \
        cmp -s "$work/plus_inf.$backend.png" "$work/cube.$backend.png"
done

# A loop that never ends where z < -3.9 (behind the sphere of radius 2): there every evaluation
# stops at the 65000-iteration budget and fails (outside), on both back ends, so the picture is
# the sphere's. Only rays that miss the sphere get there. (On llvmpipe all loops of a shader
# invocation share one count of 65535 iterations, so a runaway loop also ends the marching of
# the pixels evaluated with it; docs/language.md. Here those pixels are background anyway.)
printf -- '-- bbox: 4\nm(x[3], a[1]) {\n  i = 0;\n  while x[3] < -3.9 loop\n    i = i + 1;\n  endloop;\n  m = 4 - x[1] * x[1] - x[2] * x[2] - x[3] * x[3] - i;\n}\n' > "$work/endless.hf"
printf -- '-- bbox: 4\nm(x[3], a[1]) {\n  m = 4 - x[1] * x[1] - x[2] * x[2] - x[3] * x[3];\n}\n' > "$work/ball.hf"
for backend in gpu cpu; do
    for name in endless ball; do
        "$hfsketch" render "$work/$name.hf" -o "$work/$name.$backend.png" --size 8x8 \
            --style shaded --backend "$backend" 2> "$work/$name.$backend.err"
        check "the $name model renders on the $backend (exit 0)" test $? -eq 0
    done
    check "a loop that never ends stops at the budget, outside ($backend)" \
        cmp -s "$work/endless.$backend.png" "$work/ball.$backend.png"
done

# --eval tape: the same picture as the GLSL (one grey level apart at most, so the hit masks
# of the two PNGs are compared through their sizes only here; tests/render_gpu/tape_render_test
# compares the pixels), and a model the tape cannot express refused before anything is written.
"$hfsketch" render "$sphere" -o "$work/taped.png" --size 24x24 --eval tape --stats \
    2> "$work/taped.err"
check "--eval tape writes a PNG" test "$(png_size "$work/taped.png")" = "24 24"
check "--eval tape says so in --stats" grep -q '"evaluation":"tape"' "$work/taped.err"
expect_failure "--eval tape on a model without a tape" 1 \
    "^hfsketch render: the model cannot be evaluated as a tape: a while loop whose condition depends on the point \(line 4\)$" \
    "$work/endless.hf" -o "$work/keep.png" --svg "$work/new.svg" --eval tape
expect_failure "an unknown back end" 2 \
    "^hfsketch render: unknown --backend 'vulkan' \(gpu, cpu or auto\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --backend vulkan
expect_failure "an unknown evaluation" 2 \
    "^hfsketch render: unknown --eval 'jit' \(one of glsl, tape, tree\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --eval jit
expect_failure "--eval tree on the gpu" 2 \
    "^hfsketch render: --eval tree needs --backend cpu \(the gpu back end evaluates glsl or tape\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --eval tree --backend gpu
expect_failure "--eval glsl on the cpu" 2 \
    "^hfsketch render: --eval glsl needs --backend gpu \(the cpu back end evaluates tape or tree\)$" \
    "$sphere" -o "$work/keep.png" --svg "$work/new.svg" --eval glsl --backend cpu
expect_failure "--eval tape on the cpu for a model without a tape" 1 \
    "^hfsketch render: the model cannot be evaluated as a tape: a while loop whose condition depends on the point \(line 4\)$" \
    "$work/endless.hf" -o "$work/keep.png" --svg "$work/new.svg" --eval tape --backend cpu
# The cpu back end: by default the tape or the tree, whichever is faster on the model (timed),
# the tree where it has no tape; the same picture.
for eval in tape tree; do
    "$hfsketch" render "$sphere" -o "$work/cpu_$eval.png" --size 24x24 --backend cpu \
        --eval "$eval" --stats 2> "$work/cpu_$eval.err"
    check "--backend cpu --eval $eval says so in --stats" \
        grep -q "\"evaluation\":\"$eval\"" "$work/cpu_$eval.err"
done
check "--backend cpu: the tape draws the tree's picture" \
    cmp -s "$work/cpu_tape.png" "$work/cpu_tree.png"
"$hfsketch" render "$sphere" -o "$work/cpu_default.png" --size 24x24 --backend cpu --stats \
    2> "$work/cpu_default.err"
check "--backend cpu picks the tape or the tree by default" \
    grep -Eq '"evaluation":"(tape|tree)"' "$work/cpu_default.err"
check "--backend cpu: the default draws the tape's picture" \
    cmp -s "$work/cpu_default.png" "$work/cpu_tape.png"
"$hfsketch" render "$work/endless.hf" -o "$work/cpu_endless.png" --size 8x8 --backend cpu \
    --stats 2> "$work/cpu_endless.err"
check "--backend cpu walks the tree for a model without a tape" \
    grep -q '"evaluation":"tree"' "$work/cpu_endless.err"

printf 'm(x[3], a[1]) {\n  m = hfSphere(x);\n}\n' > "$work/bad.hf"
"$hfsketch" render "$work/bad.hf" -o "$work/keep.png" --svg "$work/new.svg" 2> "$work/bad.err"
check "a model error exits 1" test $? -eq 1
check "the diagnostic names file, line and column" \
    grep -qx "$work/bad.hf:2:7: error: hfSphere takes 3 arguments but 1 were given" "$work/bad.err"
check "a model error leaves the output untouched" test "$(cat "$work/keep.png")" = "old picture"
check "a model error writes no SVG" test ! -e "$work/new.svg"
# /proc takes no new files, but the folder looks writable to the early check (root, or mode
# bits), so these fail at the write, after the render: the SVG is written first and removed
# again when the PNG then fails; a failed SVG leaves the existing PNG as it was.
expect_failure "a PNG that cannot be created after the render" 1 \
    "^hfsketch render: cannot write '/proc/hfsketch_test.png': " \
    "$sphere" -o /proc/hfsketch_test.png --svg "$work/new.svg" --size 16x16
check "the failed PNG is not there" test ! -e /proc/hfsketch_test.png
expect_failure "an SVG that cannot be created after the render" 1 \
    "^hfsketch render: cannot write '/proc/hfsketch_test.svg': " \
    "$sphere" -o "$work/keep.png" --svg /proc/hfsketch_test.svg --size 16x16
# A read-only folder holding the output: refused before any work, the old file kept. Root
# writes whatever the mode bits say, so as root the render runs as nobody (setpriv).
readonly_folder=$work/readonly
mkdir "$readonly_folder"
printf 'old picture' > "$readonly_folder/keep.png"
chmod 555 "$readonly_folder"
as_user=()
if [ "$(id -u)" -eq 0 ]; then
    as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
    chmod 755 "$work"
fi
if [ "$(id -u)" -eq 0 ] && ! command -v setpriv > /dev/null; then
    echo "setpriv not found (util-linux): the read-only folder check is skipped as root"
else
    "${as_user[@]}" "$hfsketch" render "$sphere" -o "$readonly_folder/keep.png" --size 16x16 \
        2> "$work/readonly.err"
    check "a read-only folder exits 1" test $? -eq 1
    check "a read-only folder says why" test "$(cat "$work/readonly.err")" = \
        "hfsketch render: cannot write '$readonly_folder/keep.png': the folder '$readonly_folder' is not writable"
    check "a read-only folder keeps the old file" \
        test "$(cat "$readonly_folder/keep.png")" = "old picture"
    check "a read-only folder gets no new file" \
        test "$(find "$readonly_folder" -type f | wc -l)" -eq 1
fi
chmod 755 "$readonly_folder"

"$hfsketch" render "$sphere" -o /dev/full --size 16x16 2> "$work/full.err"
check "writing to /dev/full exits 1" test $? -eq 1
check "writing to /dev/full says why" \
    grep -qx "hfsketch render: cannot write '/dev/full': No space left on device" "$work/full.err"
check "/dev/full is still a device" test -c /dev/full

finish_checks "all hfsketch command checks passed"
