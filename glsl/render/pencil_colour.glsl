// The colour pencil (docs/rendering.md, "Colour styles"): the pencil each stroke is drawn with,
// the ink of a stroke at its pressure, the paper grain the pencil skips over and the shade of the
// contours. C++ twin: host/render/pencil_colour.hpp (same names, same order). Needs hash.glsl
// and stroke_rules.glsl.

// The shadow pencil of the cross strokes: this share of the local colour mixed k_shadow_mix of
// the way towards the blue-violet k_shadow_hue.
const float k_shadow_share = 0.55;
const vec3 k_shadow_hue = vec3(0.30, 0.24, 0.55);
const float k_shadow_mix = 0.3;
// Contours are drawn in this share of the local colour.
const float k_contour_shade = 0.35;
// The paper grain: value noise of two octaves, k_grain_frequency lattice cells per pixel (a cell
// 2.67 pixels wide) and twice that with weight k_grain_fine_weight; powers of two times small
// integers, so that the lattice point of a pixel is exact in float.
const float k_grain_frequency = 0.375;
const float k_grain_fine_weight = 0.35;
// The grain's seeds: seed + k_grain_seed (coarse) and one more (fine).
const uint k_grain_seed = 1000u;
// The tooth: 0 (the pencil skips) where the grain is below k_tooth_low, 1 above k_tooth_high,
// linear between.
const float k_tooth_low = 0.3;
const float k_tooth_high = 0.55;

// The pencil of stroke k over a surface of colour `local`: the local colour for Table 1's strokes,
// the shadow pencil for the cross strokes (k >= k_max_strokes).
vec3 pencil_colour(vec3 local, int k) {
    if (k < k_max_strokes) {
        return local;
    }
    return mix(k_shadow_share * local, k_shadow_hue, k_shadow_mix);
}

// The ink a pencil leaves at `pressure` (0 none .. 1 full) on white: 1 - pressure (1 - pencil).
vec3 stroke_rgb(vec3 pencil, float pressure) {
    return vec3(1.0) - pressure * (vec3(1.0) - pencil);
}

// The pressure of a stroke of grey `grey` (stroke_grey: 0 black .. 1 white): 1 - grey.
float stroke_pressure(float grey) {
    return 1.0 - grey;
}

// The image pixel whose surface colour a stroke takes: the pixel of its midpoint, clamped into
// the image (width, height).
ivec2 stroke_colour_pixel(vec2 mid, ivec2 image_size) {
    return clamp(ivec2(floor(mid)), ivec2(0), image_size - 1);
}

// Value noise at p (lattice units): the lattice values hash01(x, y, seed) mixed bilinearly with
// smoothstep weights.
float grain_noise(vec2 p, uint seed) {
    vec2 cell = floor(p);
    vec2 f = p - cell;
    vec2 w = f * f * (3.0 - 2.0 * f);
    uint x = uint(int(cell.x));
    uint y = uint(int(cell.y));
    float a = hash01(x, y, seed);
    float b = hash01(x + 1u, y, seed);
    float c = hash01(x, y + 1u, seed);
    float d = hash01(x + 1u, y + 1u, seed);
    return mix(mix(a, b, w.x), mix(c, d, w.x), w.y);
}

// The paper grain (0..1) at image pixel `pixel`, fixed to the paper (screen): two octaves of
// grain_noise at the pixel's centre.
float paper_grain(ivec2 pixel, uint seed) {
    vec2 p = (vec2(pixel) + 0.5) * k_grain_frequency;
    float coarse = grain_noise(p, seed + k_grain_seed);
    float fine = grain_noise(2.0 * p, seed + k_grain_seed + 1u);
    return mix(coarse, fine, k_grain_fine_weight);
}

// How much of a pencil's ink the paper takes at `pixel` (0 skips .. 1 all).
float paper_tooth(ivec2 pixel, uint seed) {
    return clamp((paper_grain(pixel, seed) - k_tooth_low) / (k_tooth_high - k_tooth_low), 0.0,
                 1.0);
}

// A pixel of ink `ink` (the strokes over it, 1 where none) on white paper of tooth `tooth`:
// mix(paper, ink, tooth).
vec3 pencil_on_paper(vec3 ink, float tooth) {
    return vec3(1.0) - tooth * (vec3(1.0) - ink);
}

// The colour of a contour over a surface of colour `local`.
vec3 contour_colour(vec3 local) {
    return k_contour_shade * local;
}
