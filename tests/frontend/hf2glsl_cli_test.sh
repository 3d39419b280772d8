#!/usr/bin/env bash
# End-to-end checks of the hf2glsl command: output, --eval against the reference values, exit
# codes and messages for bad input.
# Usage: hf2glsl_cli_test.sh HF2GLSL OTHERS_MODELS_DIR REFERENCE_DIR MODELS_DIR
set -u
hf2glsl=$1
others=$2
reference=$3
models=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=tests/check.sh
source "$(dirname "${BASH_SOURCE[0]}")/../check.sh"

# GLSL to stdout and to a file.
"$hf2glsl" "$others/sphere.hf" > "$work/sphere.glsl"
check "prints GLSL with hf_model" grep -q "float hf_model(vec3 p)" "$work/sphere.glsl"
"$hf2glsl" "$others/sphere.hf" -o "$work/out.glsl"
check "-o writes the same text" cmp -s "$work/sphere.glsl" "$work/out.glsl"

# --eval against the reference interpreter's values, within 1e-4 relative.
references=("$reference"/*.ref)
check "$reference holds the reference values of the 8 models written by others" \
    test "${#references[@]}" -eq 8 -a -f "${references[0]}"
for ref in "$reference"/*.ref; do
    name=$(basename "$ref" .ref)
    object=()
    [ "$name" = paulbourke_HF_prog_CSGobj ] && object=(--object csgobj)
    "$hf2glsl" "$others/$name.hf" "${object[@]}" --eval \
        < "$reference/$name.pts" > "$work/$name.out"
    check "--eval matches the reference for $name" awk '
        NR == FNR { want[FNR] = $1; n = FNR; next }
        { got = $1; w = want[FNR]
          if (w == "error" || got == "error") { if (w != got) bad++ ; next }
          d = got - w; if (d < 0) d = -d; s = w < 0 ? -w : w; if (s < 1) s = 1
          if (d > 1e-4 * s) bad++ }
        END { exit (bad > 0 || FNR != n) }' "$ref" "$work/$name.out"
done

# --grad prints four numbers.
echo "1 2 3" | "$hf2glsl" "$others/sphere.hf" --eval --grad > "$work/grad.out"
check "--grad gives f and the gradient" grep -qx "11 -2 -4 -6" "$work/grad.out"
echo "0 0 0" | "$hf2glsl" "$models/sphere.hf" -a 3 --eval > /dev/null
check "-a is accepted" test $? -eq 0

# An object with an s parameter: f, then s[1..3] (after the gradient with --grad); the
# coloured toy's ball centre is red (0.9, 0.1, 0.1), a point below the block blue (0, 0, 1).
attributes="$(dirname "${BASH_SOURCE[0]}")/../attributes"
printf '0 0.8 0\n0 -5 0\n' | "$hf2glsl" "$attributes/coloured_toy.hf" --eval > "$work/s.out"
check "--eval prints s after f" awk 'NR == 1 { ok = NF == 4 && $2 == 0.9 && $3 == 0.1 && $4 == 0.1 }
    NR == 2 { ok = ok && NF == 4 && $2 == 0 && $3 == 0 && $4 == 1 }
    END { exit !(ok && NR == 2) }' "$work/s.out"
echo "0 0.8 0" | "$hf2glsl" "$attributes/coloured_toy.hf" --eval --grad > "$work/sgrad.out"
check "--eval --grad prints s after the gradient" \
    awk '{ exit !(NF == 7 && $5 == 0.9 && $6 == 0.1 && $7 == 0.1) }' "$work/sgrad.out"

# --interval prints the bounds over each box (docs/interval.md): 25 - |p|^2 over [0, 1]^3 and
# [3, 4] x [0, 0] x [0, 0].
printf '0 0 0 1 1 1\n3 0 0 4 0 0\n' | "$hf2glsl" "$models/sphere.hf" --interval > "$work/interval.out"
check "--interval bounds the sphere over boxes" \
    awk 'NR == 1 { ok = $1 > 21.999 && $1 <= 22 && $2 >= 25 && $2 < 25.001 }
         NR == 2 { ok = ok && $1 > 8.999 && $1 <= 9 && $2 >= 16 && $2 < 16.001 }
         END { exit !(ok && NR == 2) }' "$work/interval.out"
echo "1 1 1 0 0 0" | "$hf2glsl" "$models/sphere.hf" --interval 2> "$work/box.err" > /dev/null
check "an inverted box exits 2" test $? -eq 2
check "an inverted box is explained" grep -q "stdin line 1: expected six numbers" "$work/box.err"

# Errors: a non-zero exit and a message, nothing written.
printf 'm(x[3], a[1]) {\n  m = hfSphere(x);\n}\n' > "$work/bad.hf"
"$hf2glsl" "$work/bad.hf" -o "$work/bad.glsl" 2> "$work/bad.err"
check "a model error exits 1" test $? -eq 1
check "the diagnostic names file, line and column" \
    grep -qx "$work/bad.hf:2:7: error: hfSphere takes 3 arguments but 1 were given" "$work/bad.err"
check "no output file after an error" test ! -e "$work/bad.glsl"
# A comment never makes a model fail: a warning on stderr, exit 0, the GLSL written.
printf -- '-- params: none\n-- bbox: 1,2,3,4\nm(x[3], a[1]) {\n  m = 1;\n}\n' > "$work/comment.hf"
"$hf2glsl" "$work/comment.hf" -o "$work/comment.glsl" 2> "$work/comment.err"
check "a comment that does not parse exits 0" test $? -eq 0
check "a comment that does not parse is a warning with the source line and a caret" \
    test "$(cat "$work/comment.err")" = "$work/comment.hf:2:1: warning: '-- bbox:' comment ignored: the bounding box must be 1, 2, 3 or 6 numbers, not 4
  -- bbox: 1,2,3,4
  ^"
check "a comment that does not parse leaves the GLSL written" \
    grep -q "float hf_model(vec3 p)" "$work/comment.glsl"
"$hf2glsl" "$work/missing.hf" 2> "$work/missing.err"
check "a missing file exits 2" test $? -eq 2
check "a missing file is explained" grep -q "cannot open model file" "$work/missing.err"
echo "1 2" | "$hf2glsl" "$models/sphere.hf" --eval 2> "$work/points.err" > /dev/null
check "a bad point line exits 2" test $? -eq 2
check "a bad point line is explained" grep -q "stdin line 1: expected three numbers" "$work/points.err"
"$hf2glsl" --help > "$work/help.txt"
check "--help describes --eval" grep -q -- "--eval" "$work/help.txt"
check "--help describes --dump-tape" grep -q -- "--dump-tape" "$work/help.txt"

# --dump-tape: the tape, one instruction a line; a model without one exits 1 with the reason.
"$hf2glsl" "$others/sphere.hf" --dump-tape > "$work/sphere.tape"
# The instructions' order among independent operands follows the order the compiler evaluates a
# call's arguments in (GCC and clang differ): the operations are compared, not the numbering.
check "--dump-tape prints the sphere's tape" test \
    "$(grep -v '^hint ' "$work/sphere.tape" | sed -E 's/^r[0-9]+ = //; s/ r[0-9]+//g' | sort | tr '\n' ,)" = \
    "add,add,const 25,field,square,square,square,sub,x,y,z,"
check "--dump-tape's field follows the last instruction" \
    test "$(grep -v '^hint ' "$work/sphere.tape" | tail -1)" = "field r9"
check "--dump-tape prints the interval hint of the hfSphere call" grep -Eqx \
    'hint r9 = hfSphere\(\[r[0-9]+ r[0-9]+ r[0-9]+\], \[0 0 0\], 5\)' "$work/sphere.tape"
printf 'my_model(x[3], a[1]) {\n    i = 0;\n    while x[1] > i loop\n        i = i + 1;\n    endloop;\n    my_model = i;\n}\n' > "$work/loop.hf"
"$hf2glsl" "$work/loop.hf" --dump-tape > "$work/none.tape" 2> "$work/none.err"
check "--dump-tape of a model without a tape exits 1" test $? -eq 1
check "--dump-tape says why a model has no tape" test "$(cat "$work/none.err")" = \
    "hf2glsl: $work/loop.hf has no tape: a while loop whose condition depends on the point (line 3)"
"$hf2glsl" "$models/sphere.hf" --bogus 2> /dev/null
check "an unknown option exits 2" test $? -eq 2

finish_checks "all hf2glsl command checks passed"
