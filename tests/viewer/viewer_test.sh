#!/usr/bin/env bash
# End-to-end checks of `hfsketch view` under an Xvfb of its own (a free display picked by
# Xvfb -displayfd, stopped at the end): the screenshot of --frames 3 matches `hfsketch render`
# of the same view for several styles and options (--eval tape too), hot reload follows good,
# broken and good edits of the model file without stopping (with --eval tape, a model without a
# tape is such an error), mouse and keys (sent through XTEST) do what README.md says, and bad
# input fails with a one-line reason (a model without a tape as `hfsketch render` says it).
# Nothing here waits for a fixed time: every wait is for an observable event (a line on the
# viewer's standard error, a screenshot file, the window title) with a generous timeout.
# Usage: viewer_test.sh HFSKETCH IMAGE_COMPARE FAKE_INPUT MODELS_DIR DIFF_DIR
# Exit status 77 (skipped) when Xvfb is not installed. The title and input checks need xprop,
# xwininfo and libXtst; without them they are skipped (and say so).
set -u
hfsketch=$1
image_compare=$2
fake_input=$3
models=$4
diffs=$5
# shellcheck source=tests/viewer/xvfb_harness.sh
source "$(dirname "${BASH_SOURCE[0]}")/xvfb_harness.sh"
# The window of the one viewer running ("" until it is mapped) and its title.
viewer_window() {
    xwininfo -root -tree 2> /dev/null | awk '/"hfsketch view/ { print $1; exit }'
}
# Without a window id xprop and xwininfo wait for a click on a window: never called so.
window_title() {
    [ -n "$1" ] || return 0
    xprop -id "$1" WM_NAME 2> /dev/null | sed 's/^[^"]*"//; s/"$//'
}
title_has() { window_title "$1" | grep -qF -- "$2"; }
title_lacks() { ! window_title "$1" | grep -qF -- "$2"; }

start_xvfb
have_x_tools=yes
if ! command -v xprop > /dev/null || ! command -v xwininfo > /dev/null; then
    have_x_tools=no
    echo "xprop or xwininfo not found (install x11-utils): title and input checks skipped"
elif ! "$fake_input"; then
    have_x_tools=no
    echo "no XTEST input (libXtst): input checks skipped"
fi

# (1) --frames 3 --screenshot against `hfsketch render` of the same options: at most 0.5% of
# the pixels may differ by more than 64 grey levels.
same_picture() { # name, model, then the options both commands get
    local name=$1 model=$2
    shift 2
    "$hfsketch" view "$model" --frames 3 --screenshot "$work/$name.view.png" "$@" \
        2> "$work/$name.view.err"
    check "view $name exits 0" test $? -eq 0
    "$hfsketch" render "$model" -o "$work/$name.render.png" "$@" 2> "$work/$name.render.err"
    check "render $name exits 0" test $? -eq 0
    check "view $name shows what render draws" \
        "$image_compare" "$work/$name.view.png" "$work/$name.render.png" 64 0.005 "$diffs/$name"
}
sphere=$models/sphere.hf
for style in shaded silhouette dither8 dither4 random strokes; do
    same_picture "sphere_$style" "$sphere" --style "$style" --size 160x120
done
# In colour: the colour styles, and a model with s in a grey style; the screenshot is RGB.
for style in colour-pencil watercolour brush; do
    same_picture "sphere_$style" "$sphere" --style "$style" --size 160x120
done
same_picture coloured_toy "$models/../tests/attributes/coloured_toy.hf" --style strokes \
    --size 160x120
png_colour_type() { od -An -tu1 -j25 -N1 "$1" | tr -d ' '; }
check "a picture in colour gives an RGB screenshot" \
    test "$(png_colour_type "$work/sphere_watercolour.view.png")" = 2
check "a grey picture gives a grey screenshot" \
    test "$(png_colour_type "$work/sphere_strokes.view.png")" = 0
same_picture torus_options "$models/torus.hf" --style strokes --size 128x144 --view 30,20 \
    --perspective 40 --threshold 0.3 --seed 3 --stroke-length 6 --light 40,80,100
same_picture blobs_random "$models/blobs.hf" --style random --size 120x120 --variation 20 \
    --seed 9 --lipschitz 4 --sub-light none
# On the tape interpreter (per-tile tapes; the whole tape with the Lipschitz marching).
same_picture tape_torus "$models/torus.hf" --eval tape --style strokes --size 128x96 --view 30,20
same_picture tape_sphere_lipschitz "$sphere" --eval tape --style shaded --size 96x96 --lipschitz 4
# On the CPU reference (its pictures uploaded), in grey and in colour.
same_picture cpu_torus "$models/torus.hf" --backend cpu --style strokes --size 128x96 --view 30,20
same_picture cpu_sphere_brush "$sphere" --backend cpu --style brush --size 96x80
same_picture cpu_tree_sphere "$sphere" --eval tree --style dither8 --size 96x96
check "--eval tree draws on the cpu" grep -q "^hfsketch view: 3 frames" \
    "$work/cpu_tree_sphere.view.err"
# --backend auto (the default): a model with over 256 KiB of GLSL goes to the cpu on a software
# rasteriser (llvmpipe would compile it for minutes), and the viewer says so.
large=$work/large.hf
# shellcheck source=tests/large_model.sh
source "$(dirname "${BASH_SOURCE[0]}")/../large_model.sh"
write_large_model "$large"
same_picture large_auto "$large" --style shaded --size 64x64
if grep -q 'llvmpipe\|softpipe' "$work/sphere_shaded.view.err"; then
    check "the large model is drawn on the cpu, and the viewer says why" grep -Eq \
        "^hfsketch view: --backend auto: the cpu: the model's GLSL is [0-9]+ KiB" \
        "$work/large_auto.view.err"
fi
check "the viewer prints its GL context" \
    grep -q "^hfsketch view: GLFW .*OpenGL 4\.5" "$work/sphere_shaded.view.err"
check "the viewer prints the draw times" \
    grep -Eq "^hfsketch view: 3 frames; full-resolution draws at 160x120: first [0-9.]+ ms, then [0-9.]+ ms on average over 2$" \
    "$work/sphere_shaded.view.err"

# (2) Hot reload: a good edit, a broken edit and a good edit of the model file while the
# viewer runs, each written to a temporary file and renamed over the model (as editors save).
live=$work/live.hf
cp "$sphere" "$live"
smaller_sphere() {
    printf '%s\n' '-- A smaller sphere off the centre' '-- bbox: 5.5' 'my_model(x[3], a[1])' '{' \
        '  array centre[3];' '  centre = [1, 1, 0];' '  my_model = hfSphere(x, centre, 3);' '}'
}
broken_sphere() {
    printf '%s\n' '-- A call with a missing argument' '-- bbox: 5.5' 'my_model(x[3], a[1])' '{' \
        '  array centre[3];' '  centre = [0, 0, 0];' '  my_model = hfSphere(x, centre);' '}'
}
save_model() { # writes standard input to the live model through a renamed temporary
    cat > "$work/live.tmp" && mv "$work/live.tmp" "$live"
}
smaller_sphere > "$work/smaller.hf"
live_options=(--style shaded --size 96x96)
"$hfsketch" render "$sphere" -o "$work/live_a.png" "${live_options[@]}" 2> /dev/null
"$hfsketch" render "$work/smaller.hf" -o "$work/live_b.png" "${live_options[@]}" 2> /dev/null
# The last version is the torus, whose bbox comment (5.7) differs from the sphere's.
"$hfsketch" render "$models/torus.hf" -o "$work/live_d.png" "${live_options[@]}" 2> /dev/null
every=2
start_viewer "$work/live.err" "$live" "${live_options[@]}" --screenshot "$work/live_%d.png" \
    --screenshot-every "$every"
# The frame number of the COUNT-th line "hfsketch view: frame F: <what>" of the viewer's
# standard error, $events (empty until then).
events=$work/live.err
event_frame() { # what, count
    local prefix="hfsketch view: frame " line frame count=0
    while IFS= read -r line; do
        case $line in
        "$prefix"*": $1")
            frame=${line#"$prefix"}
            count=$((count + 1))
            if [ "$count" -eq "$2" ]; then
                echo "${frame%%:*}"
                return
            fi
            ;;
        esac
    done < "$events"
}
has_event() { test -n "$(event_frame "$1" "$2")"; }
# The first screenshot at or after frame F, of the screenshots NAME_N.png (default live).
shot_after() { # F, NAME
    echo "$work/${2:-live}_$(((($1 + every - 1) / every) * every)).png"
}

wait_for "the viewer writes its first screenshot" test -e "$work/live_$every.png"
check "the first screenshot shows the model" \
    "$image_compare" "$work/live_$every.png" "$work/live_a.png" 64 0.005 "$diffs/live_a"

smaller_sphere | save_model
if wait_for "a good edit is reloaded" has_event "reloaded $live" 1; then
    shot=$(shot_after "$(event_frame "reloaded $live" 1)")
    wait_for "a screenshot after the reload" test -e "$shot"
    check "the reloaded model is shown" \
        "$image_compare" "$shot" "$work/live_b.png" 64 0.005 "$diffs/live_b"
fi

broken_sphere | save_model
errors="$live has errors; still showing the last good model"
if wait_for "a broken edit is reported" has_event "$errors" 1; then
    check "the diagnostic names file, line and column" \
        grep -qx "$live:7:14: error: hfSphere takes 3 arguments but 2 were given" "$work/live.err"
    shot=$(shot_after "$(event_frame "$errors" 1)")
    wait_for "a screenshot after the broken edit" test -e "$shot"
    check "the viewer keeps running after the broken edit" kill -0 "$viewer_pid"
    if [ "$have_x_tools" = yes ]; then
        window=$(viewer_window)
        check "the title says error" title_has "$window" "| error"
    fi
    check "the last good model stays on screen" \
        "$image_compare" "$shot" "$work/live_b.png" 64 0.005 "$diffs/live_broken"
fi

save_model < "$models/torus.hf"
if wait_for "the fixed model is reloaded" has_event "reloaded $live" 2; then
    shot=$(shot_after "$(event_frame "reloaded $live" 2)")
    wait_for "a screenshot after the fix" test -e "$shot"
    check "the fixed model is shown, framed by its own bbox" \
        "$image_compare" "$shot" "$work/live_d.png" 64 0.005 "$diffs/live_d"
    if [ "$have_x_tools" = yes ]; then
        wait_for "the title drops the error" title_lacks "$window" "| error"
    fi
fi
kill -TERM "$viewer_pid"
wait "$viewer_pid"
check "the viewer exits 0 on SIGTERM" test $? -eq 0
viewer_pid=""

# With --eval tape a reloaded model is drawn on the tape: one without a tape (a point-dependent
# while, as in tests/render_gpu/hfsketch_cli_test.sh) is an error of the file.
printf -- '-- bbox: 4\nm(x[3], a[1]) {\n  i = 0;\n  while x[3] < -3.9 loop\n    i = i + 1;\n  endloop;\n  m = 4 - x[1] * x[1] - x[2] * x[2] - x[3] * x[3] - i;\n}\n' > "$work/endless.hf"
no_tape="the model cannot be evaluated as a tape: a while loop whose condition depends on the point (line 4)"
cp "$sphere" "$live"
"$hfsketch" render "$models/torus.hf" -o "$work/tape_d.png" --eval tape "${live_options[@]}" \
    2> /dev/null
events=$work/tape_live.err
start_viewer "$events" "$live" --eval tape "${live_options[@]}" \
    --screenshot "$work/tape_live_%d.png" --screenshot-every "$every"
wait_for "the tape viewer writes its first screenshot" test -e "$work/tape_live_$every.png"
save_model < "$work/endless.hf"
if wait_for "a model without a tape is reported" has_event "$errors" 1; then
    check "the viewer says why" grep -qxF "hfsketch view: $no_tape" "$events"
    check "the tape viewer keeps running" kill -0 "$viewer_pid"
fi
save_model < "$models/torus.hf"
if wait_for "the next good model is reloaded" has_event "reloaded $live" 1; then
    shot=$(shot_after "$(event_frame "reloaded $live" 1)" tape_live)
    wait_for "a screenshot after the reload" test -e "$shot"
    check "the reloaded model is drawn on the tape" \
        "$image_compare" "$shot" "$work/tape_d.png" 64 0.005 "$diffs/tape_live_d"
fi
kill -TERM "$viewer_pid"
wait "$viewer_pid"
check "the tape viewer exits 0 on SIGTERM" test $? -eq 0
viewer_pid=""

# (3) Mouse and keys, with the viewer waiting for input as when a person uses it. Each step
# waits for the title to show the change; C then writes what is shown.
written_count() { grep -c "^hfsketch view: wrote " "$work/input.err"; }
more_written() { test "$(written_count)" -gt "$1"; }
has_window() { test -n "$(viewer_window)"; }
last_written() { sed -n 's/^hfsketch view: wrote //p' "$work/input.err" | tail -n 1; }
screenshot_matches() { # what, count of screenshots before, name, then the render options
    local what=$1 before=$2 name=$3
    shift 3
    "$fake_input" key c
    if wait_for "C writes a screenshot ($what)" more_written "$before"; then
        "$hfsketch" render "$sphere" -o "$work/$name.render.png" "$@" 2> /dev/null
        check "$what" "$image_compare" "$(last_written)" "$work/$name.render.png" 64 0.005 \
            "$diffs/$name"
    fi
}
if [ "$have_x_tools" = yes ]; then
    start_viewer "$work/input.err" "$sphere" --style strokes --size 160x120 \
        --screenshot "$work/input_%d.png"
    wait_for "the window appears" has_window
    window=$(viewer_window)
    wait_for "the title shows the frame time" title_has "$window" " ms"
    check "the title shows the style and its settings" title_has "$window" \
        "hfsketch view: sphere.hf | strokes | view 0,0 | threshold 0.20 | variation 10 | seed 1 | stroke 8 px | "
    read -r x0 y0 <<< "$([ -n "$window" ] && xwininfo -id "$window" |
        awk '/Absolute upper-left X/ { x = $NF } /Absolute upper-left Y/ { y = $NF } END { print x, y }')"
    "$fake_input" move $((x0 + 80)) $((y0 + 60)) key 1
    wait_for "key 1 selects shaded" title_has "$window" "| shaded |"
    screenshot_matches "the screenshot is the shaded picture" 0 input_shaded --size 160x120 \
        --style shaded
    # A left drag of 50 pixels to the right: -20 degrees of azimuth.
    "$fake_input" press 1 move $((x0 + 130)) $((y0 + 60)) release 1
    wait_for "a left drag orbits" title_has "$window" "| view -20,0 |"
    wait_for "the picture is refined to full resolution" title_lacks "$window" "| preview"
    screenshot_matches "the orbit matches --view -20,0" 1 input_orbit --size 160x120 \
        --style shaded --view -20,0
    "$fake_input" key r key 3 key t key t shift-key v key s key d key d shift-key d
    wait_for "keys change the settings" title_has "$window" \
        "| dither8 | view 0,0 | threshold 0.24 | variation 8 | seed 2 | stroke 9 px | "
    keys_options=(--style dither8 --threshold 0.24 --variation 8 --seed 2 --stroke-length 9)
    screenshot_matches "the keys' settings match render" 2 input_keys --size 160x120 \
        "${keys_options[@]}"
    # A resized window is drawn at its new size, the picture's top-left corner at the window's.
    "$fake_input" resize "$window" 200 100
    screenshot_matches "a resized window shows the picture of its size" 3 input_resized \
        --size 200x100 "${keys_options[@]}"
    # The keys of the picture options; H's list of keys is drawn over the window, not into
    # screenshots.
    "$fake_input" key 6 key x key o key n key w key e shift-key e shift-key e
    wait_for "the picture option keys change the settings" title_has "$window" \
        "| strokes | view 0,0 | threshold 0.24 | variation 8 | seed 2 | stroke 9 px | direction paper | anchor screen | crosshatch | lines contour 3 px, crease 55 | H: keys"
    picture_options=(--style strokes --threshold 0.24 --variation 8 --seed 2 --stroke-length 9
        --stroke-direction paper --stroke-anchor screen --crosshatch --line-width 3
        --crease-angle 55)
    screenshot_matches "the picture option keys' settings match render" 4 input_picture \
        --size 200x100 "${picture_options[@]}"
    "$fake_input" key h
    screenshot_matches "a screenshot with the list of keys shown is the picture alone" 5 \
        input_help --size 200x100 "${picture_options[@]}"
    "$fake_input" key q
    wait "$viewer_pid"
    check "Q quits with status 0" test $? -eq 0
    viewer_pid=""
fi

# (4) Bad input: status and one line naming the problem.
run_with=() # a command prefix for the next expect_failure (env -u VAR)
expect_failure() { # description, status, message (grep -E), then the arguments of view
    local what=$1 status=$2 message=$3
    shift 3
    "${run_with[@]}" "$hfsketch" view "$@" > "$work/out.txt" 2> "$work/err.txt"
    local got=$?
    check "$what exits $status" test "$got" -eq "$status"
    check "$what says why" grep -Eq -- "$message" "$work/err.txt"
}
expect_failure "an unknown style" 2 \
    "^hfsketch view: unknown --style 'crayon' \(one of shaded, silhouette, dither8, dither4, random, strokes, colour-pencil, watercolour, brush\)$" \
    "$sphere" --style crayon --frames 1
expect_failure "a missing model" 2 "^hfsketch view: cannot open model file" \
    "$work/missing.hf" --frames 1
expect_failure "--screenshot-every without --screenshot" 2 \
    "^hfsketch view: --screenshot-every needs --screenshot FILE$" "$sphere" --screenshot-every 2
expect_failure "a negative --frames" 2 "^hfsketch view: bad --frames" "$sphere" --frames -1
expect_failure "a screenshot folder that does not exist" 1 \
    "^hfsketch view: cannot write '$work/no/such/shot.png': the folder '$work/no/such' does not exist$" \
    "$sphere" --frames 1 --screenshot "$work/no/such/shot.png"
broken_sphere > "$work/broken.hf"
expect_failure "a model with errors at start" 1 \
    "^$work/broken.hf:7:14: error: hfSphere takes 3 arguments but 2 were given$" \
    "$work/broken.hf" --frames 1
expect_failure "--eval tape on a model without a tape" 1 \
    "^hfsketch view: the model cannot be evaluated as a tape: a while loop whose condition depends on the point \(line 4\)$" \
    "$work/endless.hf" --eval tape --frames 1 --screenshot "$work/never.png"
check "a model refused with --eval tape leaves no screenshot" test ! -e "$work/never.png"
expect_failure "an unknown --eval" 2 "^hfsketch view: unknown --eval 'jit' \(one of glsl, tape" \
    "$sphere" --eval jit --frames 1
expect_failure "--eval tree on the gpu" 2 \
    "^hfsketch view: --eval tree needs --backend cpu \(the gpu back end evaluates glsl or tape\)$" \
    "$sphere" --eval tree --backend gpu --frames 1
expect_failure "--eval glsl on the cpu" 2 \
    "^hfsketch view: --eval glsl needs --backend gpu \(the cpu back end evaluates tape or tree\)$" \
    "$sphere" --eval glsl --backend cpu --frames 1
expect_failure "an unknown --backend" 2 "^hfsketch view: unknown --backend 'vulkan' \(gpu, cpu or auto\)$" \
    "$sphere" --backend vulkan --frames 1
run_with=(env -u DISPLAY -u WAYLAND_DISPLAY)
expect_failure "no display" 1 "^hfsketch view: cannot open a window: " "$sphere" --frames 1
run_with=()
"$hfsketch" view --help > "$work/help.txt"
for option in --style --size --bbox --threshold --light --sub-light --variation --seed \
    --marching --eval --lipschitz -a --object --view --perspective --stroke-length \
    --backend --screenshot --frames --screenshot-every; do
    check "--help describes $option" grep -q -- "$option" "$work/help.txt"
done
"$hfsketch" render --help > "$work/render_help.txt"
eval_help() { grep -- '^ *--eval ' "$1"; }
check "--help describes --eval as render's does" \
    test "$(eval_help "$work/help.txt")" = "$(eval_help "$work/render_help.txt")"

finish_checks "all hfsketch view checks passed"
