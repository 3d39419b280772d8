// The brush of --style brush (docs/rendering.md, "Colour styles"): a stroke k_brush_length times
// the pencil's, whose half width W p(u) follows a pressure profile along it (u in [0, 1] from its
// start) that rises fast and tapers to a point, varied per stroke by a hash of (block, k, seed).
// C++ twin: host/render/brush.hpp (same names, same order). Needs hash.glsl.

// The brush stroke's length in pencil stroke lengths.
const float k_brush_length = 1.5;
// W, the half width at full pressure (pixels): k_brush_width + k_brush_width_range * hash.
const float k_brush_width = 2.0;
const float k_brush_width_range = 1.0;
// Where the pressure is full (u): k_brush_rise + k_brush_rise_range * hash.
const float k_brush_rise = 0.12;
const float k_brush_rise_range = 0.12;
// The exponent of the taper (1 - u)^taper: k_brush_taper + k_brush_taper_range * hash.
const float k_brush_taper = 0.5;
const float k_brush_taper_range = 0.5;
// The share of the stroke's pressure where the profile is 0 (its ink pales towards the tips).
const float k_brush_pressure_floor = 0.55;
// The hashes of a stroke's shape use seeds seed + k_brush_seed + 3 k + 0, 1, 2.
const uint k_brush_seed = 16u;

// A brush stroke's shape: W (pixels) and its profile's rise and taper.
struct BrushShape {
    float width;
    float rise;
    float taper;
};

// The shape of stroke k of block (bx, by).
BrushShape brush_shape(uint bx, uint by, int k, uint seed) {
    uint s = seed + k_brush_seed + 3u * uint(k);
    BrushShape shape;
    shape.width = k_brush_width + k_brush_width_range * hash01(bx, by, s);
    shape.rise = k_brush_rise + k_brush_rise_range * hash01(bx, by, s + 1u);
    shape.taper = k_brush_taper + k_brush_taper_range * hash01(bx, by, s + 2u);
    return shape;
}

// The pressure profile p(u) = min(u / rise, 1) (1 - u)^taper on [0, 1], 0 outside: 0 at both
// ends, most shortly after the rise.
float brush_profile(BrushShape shape, float u) {
    if (u < 0.0 || u > 1.0) {
        return 0.0;
    }
    return min(u / shape.rise, 1.0) * pow(1.0 - u, shape.taper);
}

// Farthest a brush stroke of a block can cover from the block centre (pixels): the stroke's
// centre (k_particle_reach), half its length and the widest W.
float brush_reach(float stroke_length) {
    return k_particle_reach + 0.5 * k_brush_length * stroke_length + k_brush_width +
           k_brush_width_range;
}

// Whether the stroke [a, b] of `shape` covers point q: q projects to u in [0, 1] on the axis and
// lies closer to it than W p(u); `u` is set to the projection (0 for a degenerate stroke).
bool brush_covers(vec2 q, vec2 a, vec2 b, BrushShape shape, out float u) {
    vec2 ab = b - a;
    float len2 = dot(ab, ab);
    u = 0.0;
    if (len2 <= 0.0) {
        return false;
    }
    u = dot(q - a, ab) / len2;
    return length(q - (a + ab * u)) < shape.width * brush_profile(shape, u);
}

// The pressure at u of a stroke pressed with `pressure`: paler towards the tips.
float brush_pressure(BrushShape shape, float pressure, float u) {
    return pressure * (k_brush_pressure_floor + (1.0 - k_brush_pressure_floor) *
                                                    brush_profile(shape, u));
}
