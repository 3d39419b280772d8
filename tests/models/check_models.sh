#!/usr/bin/env bash
# Checks every model of models/: the header comment lines of models/README.md, that hf2glsl
# accepts it, and the inside/outside points of tests/models/points.txt (f >= 0 inside).
# Usage: check_models.sh HF2GLSL MODELS_DIR [POINTS_FILE]
set -u
hf2glsl=$1
models=$2
points=${3:-$(dirname "$0")/points.txt}
passed=0
failed=0
fail() {
    echo "FAIL: $*"
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for model in "$models"/*.hf; do
    name=$(basename "$model")
    ok=1
    # the leading comment block: a description, a bbox line, a primitives line
    header=$(awk '/^--/ { print; next } { exit }' "$model")
    first=$(head -n 1 "$model")
    if [[ ! $first =~ ^--\ [^\ ] ]] || [[ $first =~ ^--\ (bbox|params|primitives): ]]; then
        fail "$name: the first line is not a '-- description' comment"
        ok=0
    fi
    if ! grep -Eq '^-- bbox: *-?[0-9.]+( *, *-?[0-9.]+)*$' <<< "$header"; then
        fail "$name: no '-- bbox: numbers' line in the leading comments"
        ok=0
    else
        count=$(grep -E '^-- bbox:' <<< "$header" | sed 's/^-- bbox://' | tr ',' '\n' | grep -c .)
        if [[ $count != 1 && $count != 3 && $count != 6 ]]; then
            fail "$name: the bbox line has $count numbers (1, 3 or 6 expected)"
            ok=0
        fi
    fi
    if ! grep -Eq '^-- primitives: ' <<< "$header"; then
        fail "$name: no '-- primitives:' line in the leading comments"
        ok=0
    fi
    if grep -q $'\r' "$model"; then
        fail "$name: has CR line ends"
        ok=0
    fi
    # a model that reads a[] of its main object (size > 1) documents its parameters
    if grep -Eq '^my_model\(x\[3\], *a\[[2-9]' "$model" && ! grep -Eq '^-- params: ' <<< "$header"; then
        fail "$name: reads a[] parameters but has no '-- params:' line"
        ok=0
    fi
    if ! "$hf2glsl" "$model" > /dev/null 2> "$work/err"; then
        fail "$name: hf2glsl rejects it: $(head -n 3 "$work/err")"
        ok=0
    fi
    # inside/outside points
    grep -E "^$name " "$points" > "$work/pts" || true
    if [[ -s $work/pts ]]; then
        awk '{ print $2, $3, $4 }' "$work/pts" > "$work/xyz"
        if "$hf2glsl" "$model" --eval < "$work/xyz" > "$work/f" 2> "$work/err"; then
            # f is the first field (an object with s prints its attributes after it)
            bad=$(cut -d ' ' -f 1 "$work/f" | paste -d ' ' "$work/pts" - | awk '
                { want = $5; f = $NF; label = ""; for (i = 6; i < NF; i++) label = label " " $i
                  inside = (f != "error" && f + 0 >= 0)
                  if ((want == "in") != inside) printf "%s (want %s, f = %s);", label, want, f }')
            if [[ -n $bad ]]; then
                fail "$name: wrong side at:$bad"
                ok=0
            fi
        else
            fail "$name: --eval failed: $(head -n 3 "$work/err")"
            ok=0
        fi
    else
        fail "$name: no points in $(basename "$points")"
        ok=0
    fi
    if [[ $ok == 1 ]]; then
        passed=$((passed + 1))
    else
        failed=$((failed + 1))
    fi
done
echo "$passed passed, $failed failed"
[[ $failed == 0 ]]
