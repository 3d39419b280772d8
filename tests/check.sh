# shellcheck shell=bash
# Sourced by the end-to-end test scripts: `check DESCRIPTION COMMAND...` runs COMMAND and prints
# "ok: DESCRIPTION" or "FAILED: DESCRIPTION", counting the failures; `finish_checks MESSAGE`
# exits 1 when any check failed, else prints MESSAGE and exits 0.
failures=0
check() {
    local what=$1
    shift
    if "$@"; then
        echo "ok: $what"
    else
        echo "FAILED: $what"
        failures=$((failures + 1))
    fi
}
finish_checks() {
    if [ "$failures" -gt 0 ]; then
        echo "$failures check(s) failed"
        exit 1
    fi
    echo "$1"
    exit 0
}
