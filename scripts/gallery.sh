#!/usr/bin/env bash
# Renders docs/gallery/: our answers to the paper's figures (2, 4, 5, 7, 8) with the paper's
# rules (--lines paper --stroke-direction paper --stroke-anchor screen), then before/after
# pictures of the three problems the paper leaves open (issue 7: line width, creases, strokes on
# flat faces) and of a face looking straight at the viewer (issue 16), the colour styles of the
# paper's future work (issue 13) on the chair, ant, tiger, sample model and the still life, each
# with the command
# that made it, and writes docs/gallery/README.md listing
# them. Usage: scripts/gallery.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
hfsketch_setup
out=docs/gallery
mkdir -p "$out"
hfsketch="$HFSKETCH_BUILD_DIR/host/hfsketch"
index="$out/README.md"
{
    echo "# Gallery: the paper's figures with our models"
    echo
    echo "Made by \`scripts/gallery.sh\` (600x600, EGL on whatever GL the machine has)."
    echo "Each picture is followed by the command that made it."
    echo
} > "$index"

# figure TITLE FILE ARGS...: renders one picture and lists it in the index.
figure() {
    local title=$1 file=$2
    shift 2
    "$hfsketch" render "$@" -o "$out/$file"
    {
        echo "### $title"
        echo
        echo "![$title]($file)"
        echo
        echo '```sh'
        echo "hfsketch render $* -o docs/gallery/$file"
        echo '```'
        echo
    } >> "$index"
}

echo "## Fig. 2: shading and silhouette of a sphere" >> "$index"
figure "Fig. 2a: Lambert shading" fig2a_sphere_shaded.png models/sphere.hf --lines paper --style shaded
figure "Fig. 2b: silhouette, |cos| < 0.2" fig2b_sphere_silhouette.png models/sphere.hf --lines paper --style silhouette --threshold 0.2

echo "## Fig. 4: ordered dithering with two lights" >> "$index"
figure "Fig. 4a: 8x8 dithering, main light only" fig4a_sphere_dither8_one_light.png models/sphere.hf --lines paper --style dither8 --sub-light none
figure "Fig. 4b: 8x8 dithering, main and sub light" fig4b_sphere_dither8.png models/sphere.hf --lines paper --style dither8
figure "Fig. 4c: 4x4 dithering, main light only" fig4c_sphere_dither4_one_light.png models/sphere.hf --lines paper --style dither4 --sub-light none
figure "Fig. 4d: 4x4 dithering, main and sub light" fig4d_sphere_dither4.png models/sphere.hf --lines paper --style dither4

echo "## Fig. 5: random dithering" >> "$index"
figure "Fig. 5a: variation 10" fig5a_sphere_random10.png models/sphere.hf --lines paper --style random --variation 10
figure "Fig. 5b: variation 20" fig5b_sphere_random20.png models/sphere.hf --lines paper --style random --variation 20

echo "## Fig. 7: pencil strokes" >> "$index"
figure "Fig. 7: strokes along v x grad f" fig7_sphere_strokes.png models/sphere.hf --lines paper --stroke-direction paper --stroke-anchor screen --style strokes

echo "## Fig. 8: the paper's subjects in pencil strokes" >> "$index"
figure "Fig. 8a: chair" fig8a_chair.png models/chair.hf --lines paper --stroke-direction paper --stroke-anchor screen --style strokes --threshold 0.3
figure "Fig. 8b: ant" fig8b_ant.png models/ant.hf --lines paper --stroke-direction paper --stroke-anchor screen --style strokes --threshold 0.3
figure "Fig. 8c: tiger" fig8c_tiger.png models/tiger.hf --lines paper --stroke-direction paper --stroke-anchor screen --style strokes --threshold 0.4
figure "Fig. 8d: sample HyperFun model" fig8d_sample.png models/sample.hf --lines paper --stroke-direction paper --stroke-anchor screen --style strokes --threshold 0.3
echo "## Beyond the paper: even lines, creases, strokes on flat faces" >> "$index"
echo "Each pair: the paper's rule, then ours (the defaults)." >> "$index"
figure "1 before: the paper's silhouette, |cos| < 0.3 (thin or missing on the flat parts)" \
    beyond1_chair_silhouette_paper.png models/chair.hf --lines paper --style silhouette --threshold 0.3
figure "1 after: contour lines 2 pixels wide" \
    beyond1_chair_silhouette_contour.png models/chair.hf --style silhouette
figure "2 before: the paper's silhouette finds no edge of the cube" \
    beyond2_cube_paper.png models/cube.hf --lines paper --style silhouette
figure "2 after: contour and crease lines (--crease-angle 60)" \
    beyond2_cube_contour.png models/cube.hf --style silhouette
figure "3 before: a face towards the viewer, s = v x grad f vanishes: (1, 0) everywhere" \
    beyond3_cube_facing_paper.png models/cube.hf --view 0,54.7344 --lines paper --stroke-direction paper --stroke-anchor screen
figure "3 after: the hatch angle, 45 degrees (--stroke-direction form), contour lines" \
    beyond3_cube_facing_form.png models/cube.hf --view 0,54.7344
figure "3 after, a round model: the ant with --crosshatch" \
    beyond3_ant_crosshatch.png models/ant.hf --crosshatch
# Issue 16: a face looking straight at the viewer. The "before" picture was made by the form
# rule of hfsketch a6002df (a tangent fixed by the normal), which this one no longer has, so it
# is kept as a file and only listed here.
{
    echo "### 4 before: the block face-on, form strokes from a tangent fixed by the normal (hfsketch a6002df): vertical or horizontal block by block"
    echo
    echo "![4 before](beyond4_block_face_on_before.png)"
    echo
    echo '```sh'
    echo "hfsketch render models/block.hf -o docs/gallery/beyond4_block_face_on_before.png   # at a6002df"
    echo '```'
    echo
} >> "$index"
figure "4 after: the block face-on, every stroke at the hatch angle (45 degrees)" \
    beyond4_block_face_on_after.png models/block.hf
figure "4 after, turned by 5 degrees: the face keeps one direction, the thin side faces follow s" \
    beyond4_block_tilted_after.png models/block.hf --view 5,2.5
echo "## Colour: the paper's future work (colour pencil, watercolour, brush)" >> "$index"
echo "The still life's colours are its own (its attribute array s); the others have none and are" >> "$index"
echo "drawn in one \`--colour\`." >> "$index"
for style in colour-pencil watercolour brush; do
    figure "$style: the still life (models/still_life.hf)" "colour_${style}_still_life.png" \
        models/still_life.hf --style "$style" --view 25,20
    figure "$style: chair" "colour_${style}_chair.png" models/chair.hf --style "$style" \
        --colour 0.63,0.32,0.18
    figure "$style: ant" "colour_${style}_ant.png" models/ant.hf --style "$style" \
        --colour 0.55,0.29,0.13
    figure "$style: tiger" "colour_${style}_tiger.png" models/tiger.hf --style "$style" \
        --colour 0.88,0.53,0.17
    figure "$style: sample HyperFun model" "colour_${style}_sample.png" models/sample.hf \
        --style "$style" --colour 0.29,0.47,0.71
done
# The ant's turntable: 12 frames, 30 degrees apart (strokes on surface particles).
mkdir -p "$out/turntable"
"$hfsketch" render models/ant.hf --turntable 12 --size 300x300 -o "$out/turntable/ant.png"
{
    echo "### Turntable: the ant, 12 frames 30 degrees apart (300x300)"
    echo
    for frame in 00 01 02 03 04 05 06 07 08 09 10 11; do
        echo "![frame $frame](turntable/ant_$frame.png)"
    done
    echo
    echo '```sh'
    echo "hfsketch render models/ant.hf --turntable 12 --size 300x300 -o docs/gallery/turntable/ant.png"
    echo '```'
    echo
} >> "$index"
echo "gallery written to $out"
