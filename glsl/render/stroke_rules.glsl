// Pencil-stroke rules (docs/rendering.md, "Strokes"): Table 1 of the paper, the offsets of the
// extra strokes, the ink grey and the point-to-segment distance that decides inked pixels.
// C++ twin: host/render/stroke_rules.hpp (same names, same order). Needs hash.glsl.

// Most strokes a mega-pixel can get from Table 1.
const int k_max_strokes = 3;
// Most strokes a mega-pixel can get with --crosshatch: Table 1's 3 and 2 across them.
const int k_max_block_strokes = 5;
// Ink grey of a stroke is this times E_block (0 black .. 1 white).
const float k_stroke_ink = 0.75;
// A pixel is inked when its centre is closer than this to the stroke segment (pixels); not 0.5,
// which strokes at 30 and 60 degrees through a pixel centre meet exactly (stroke_rules.hpp).
const float k_stroke_half_width = 0.49;
// Below this length the screen stroke direction falls back to (1, 0).
const float k_min_direction_length = 1e-6;
// StrokeDirection::Form: below this screen length of s the direction turns towards the
// hatching direction, fully at 0.
const float k_flat_direction = 0.5;
// StrokeAnchor::Surface (particles.glsl): where the cell grid starts, in cells from the box's
// min corner; the particle search's reach; farthest a particle a block owns lies from the
// block's stroke centre (stroke_rules.hpp says why).
const vec3 k_cell_phase = vec3(0.31831, 0.27183, 0.14142);
const float k_block_half_diagonal = 5.656854249492381;
const float k_min_particle_facing = 0.35;
const int k_max_particle_radius = 6;
const float k_particle_reach = 6.4;

// #{entries of D(8) greater than intensity}, i.e. the dither count of a mega-pixel with
// intensity I = 64 E: D(8) holds each of 0..63 once, so this is clamp(63 - floor(I), 0, 64).
int black_count(float intensity) {
    return clamp(63 - int(floor(intensity)), 0, 64);
}

// Table 1: black 0-9 -> 0, 10-32 -> 1, 33-48 -> 2, 49-64 -> 3 strokes.
int strokes_for_black_count(int black) {
    if (black <= 9) {
        return 0;
    }
    if (black <= 32) {
        return 1;
    }
    if (black <= 48) {
        return 2;
    }
    return 3;
}

// Unit screen direction (x right, y down) of the strokes of a block whose centre ray has
// direction v and unit outward normal n: s = v x grad with grad along -n, in screen coordinates
// (dot(s, right), -dot(s, up)), normalized; (1, 0) when shorter than 1e-6.
vec2 stroke_direction(vec3 v, vec3 n, vec3 right, vec3 up) {
    vec3 s = cross(v, -n);
    vec2 screen = vec2(dot(s, right), -dot(s, up));
    float len = length(screen);
    if (len < k_min_direction_length) {
        return vec2(1.0, 0.0);
    }
    return screen / len;
}

// Farthest a stroke of a block can ink from the block centre, in pixels: the stroke's centre
// (a particle within k_particle_reach, or the offset |p (2.5 + u1) + s (u2 - 0.5) 2| < 4.5),
// half the stroke length and the half width.
float stroke_reach(float stroke_length) {
    return k_particle_reach + 0.5 * stroke_length + k_stroke_half_width;
}

// The screen direction of the hatching on a surface with unit normal n: the screen direction
// hatch (from --hatch-angle, host/render/stroke_rules.hpp's hatch_screen_direction) as a
// vector w of the view plane, projected onto the tangent plane (w - n dot(n, w)) and back onto
// the screen. Continuous in n; equal to hatch where the surface faces the viewer.
vec2 hatch_direction(vec3 n, vec3 right, vec3 up, vec2 hatch) {
    vec3 w = hatch.x * right - hatch.y * up;
    vec3 h = w - n * dot(n, w);
    return vec2(dot(h, right), -dot(h, up));
}

// A unit screen direction as a doubled angle (cos 2a, sin 2a): strokes have no sense, so
// directions u and -u are the same and blend without cancelling.
vec2 doubled_angle(vec2 u) {
    return vec2(u.x * u.x - u.y * u.y, 2.0 * u.x * u.y);
}

// StrokeDirection::Form: the screen direction of s (as stroke_direction) blended, by doubled
// angles, with hatch_direction(n, right, up, hatch), the weight of the hatching 1 - t^2 (3 - 2t)
// for t = min(|s_screen| / k_flat_direction, 1); hatch where the blend vanishes.
vec2 form_direction(vec3 v, vec3 n, vec3 right, vec3 up, vec2 hatch) {
    vec3 s = cross(v, -n);
    vec2 screen = vec2(dot(s, right), -dot(s, up));
    float len = length(screen);
    vec2 h = hatch_direction(n, right, up, hatch);
    float hatch_len = length(h);
    float t = min(len / k_flat_direction, 1.0);
    float weight = 1.0 - t * t * (3.0 - 2.0 * t);
    vec2 a = len >= k_min_direction_length ? doubled_angle(screen / len) : vec2(0.0);
    vec2 b = hatch_len >= k_min_direction_length ? doubled_angle(h / hatch_len) : vec2(0.0);
    vec2 d = (1.0 - weight) * a + weight * b;
    if (length(d) < k_min_direction_length) {
        return hatch;
    }
    float angle = 0.5 * atan(d.y, d.x);
    return vec2(cos(angle), sin(angle));
}

// Centre offset of stroke k (0, 1, 2) of block (bx, by) from the block centre, in pixels; s is
// the unit screen direction. offset_0 = 0; with p = (-s.y, s.x),
// u1 = hash01(bx, by, seed + 2k), u2 = hash01(bx, by, seed + 2k + 1):
// offset_1 = p (2.5 + u1) + s (u2 - 0.5) 2, offset_2 = -p (2.5 + u1) + s (u2 - 0.5) 2.
// Cross strokes k = 3, 4 (which run along p): offset = +-s (1.5 + u1).
vec2 stroke_offset(int k, vec2 s, uint bx, uint by, uint seed) {
    if (k == 0) {
        return vec2(0.0);
    }
    vec2 p = vec2(-s.y, s.x);
    float u1 = hash01(bx, by, seed + 2u * uint(k));
    float u2 = hash01(bx, by, seed + 2u * uint(k) + 1u);
    if (k >= k_max_strokes) {
        return (k == 3 ? 1.0 : -1.0) * s * (1.5 + u1);
    }
    float side = (k == 1) ? 1.0 : -1.0;
    return side * p * (2.5 + u1) + s * (u2 - 0.5) * 2.0;
}

// Ink grey (0 black .. 1 white) of the strokes of a block with light E_block.
float stroke_grey(float e_block) {
    return k_stroke_ink * e_block;
}

// Distance from point q to the segment [a, b] (pixels); a degenerate segment is a point.
float segment_distance(vec2 q, vec2 a, vec2 b) {
    vec2 ab = b - a;
    float len2 = dot(ab, ab);
    float t = (len2 > 0.0) ? clamp(dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
    return length(q - (a + ab * t));
}
