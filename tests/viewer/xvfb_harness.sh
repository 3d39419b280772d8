# shellcheck shell=bash
# Sourced by the viewer's test scripts: a work folder, an Xvfb of its own (a free display picked
# by Xvfb -displayfd), check and wait_for, and a cleanup that stops the viewer under test
# (viewer_pid), Xvfb and removes the work folder. Nothing waits for a fixed time: every wait is
# for an observable event with a generous timeout.
#
# After sourcing: start_xvfb (exits 77, skipped, when Xvfb is not installed), then the checks
# (check, from tests/check.sh), then finish_checks (the exit status).

work=$(mktemp -d)
xvfb_pid=""
# The viewer under test and the file its standard error goes to (quoted when it exits early).
viewer_pid=""
viewer_log=""
viewer_status=""
cleanup() {
    if [ -n "$viewer_pid" ]; then
        kill "$viewer_pid" 2> /dev/null
        wait "$viewer_pid" 2> /dev/null
    fi
    if [ -n "$xvfb_pid" ]; then
        kill "$xvfb_pid" 2> /dev/null
        wait "$xvfb_pid" 2> /dev/null
    fi
    rm -rf "$work"
}
trap cleanup EXIT
# shellcheck source=tests/check.sh
source "$(dirname "${BASH_SOURCE[0]}")/../check.sh"
# Seconds any one wait may take: shader compiles on a busy machine with software GL are slow.
timeout_s=300
# wait_for DESCRIPTION COMMAND...: polls COMMAND until it succeeds. Fails the test (and stops
# waiting) after timeout_s seconds, or as soon as Xvfb or the viewer under test has exited.
# With wait_quietly=yes a success prints nothing.
wait_quietly=no
wait_for() {
    local what=$1
    shift
    local start=$SECONDS
    until "$@"; do
        if [ $((SECONDS - start)) -ge "$timeout_s" ]; then
            echo "FAILED: $what (nothing after ${timeout_s}s)"
            failures=$((failures + 1))
            return 1
        fi
        if [ -n "$xvfb_pid" ] && ! kill -0 "$xvfb_pid" 2> /dev/null; then
            echo "FAILED: $what (Xvfb exited: $(tr '\n' ' ' < "$work/xvfb.log"))"
            failures=$((failures + 1))
            return 1
        fi
        if [ -n "$viewer_pid" ] && ! kill -0 "$viewer_pid" 2> /dev/null; then
            note_viewer_exit
            echo "FAILED: $what (the viewer exited, $viewer_exit)"
            failures=$((failures + 1))
            return 1
        fi
        sleep 0.1
    done
    if [ "$wait_quietly" != yes ]; then
        echo "ok: $what"
    fi
}

# start_viewer LOG ARGUMENTS...: `hfsketch view ARGUMENTS` in the background, its standard error
# into LOG (quoted should it exit during a wait).
start_viewer() {
    viewer_log=$1
    shift
    "$hfsketch" view "$@" 2> "$viewer_log" &
    viewer_pid=$!
    viewer_status=""
}
# Sets viewer_exit to "status N: the last lines of its standard error" for a viewer that has
# exited. The status is kept: a second wait for the same process would not know it.
note_viewer_exit() {
    if [ -z "$viewer_status" ]; then
        wait "$viewer_pid"
        viewer_status=$?
    fi
    viewer_exit="status $viewer_status"
    if [ -s "$viewer_log" ]; then
        viewer_exit+=": $(tail -n 5 "$viewer_log" | tr '\n' ' ')"
    fi
}

# Starts Xvfb and exports its DISPLAY.
start_xvfb() {
    if ! command -v Xvfb > /dev/null; then
        echo "Xvfb not found (install xvfb): skipped"
        exit 77
    fi
    # Xvfb writes the display number to fd 3 once it accepts connections. -noreset: by
    # default the server resets when its last client disconnects, and a viewer started just
    # after the previous one exited could not open the display during the reset ("X11: Failed
    # to open display", seen once in CI and once in twelve runs here).
    Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3> "$work/display" \
        2> "$work/xvfb.log" &
    xvfb_pid=$!
    wait_for "Xvfb reports its display" test -s "$work/display" || exit 1
    DISPLAY=:$(head -n 1 "$work/display")
    export DISPLAY
    echo "Xvfb on display $DISPLAY"
}
