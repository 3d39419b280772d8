// Pencil-stroke rules (docs/rendering.md, "Strokes"): Table 1 of the paper, the offsets of the
// extra strokes, the ink grey and the point-to-segment distance that decides inked pixels.
// C++ twin: host/render/stroke_rules.hpp (same names, same order). Needs hash.glsl.

// Most strokes a mega-pixel can get (Table 1).
const int k_max_strokes = 3;
// Ink grey of a stroke is this times E_block (0 black .. 1 white).
const float k_stroke_ink = 0.75;
// A pixel is inked when its centre is closer than this to the stroke segment (pixels).
const float k_stroke_half_width = 0.5;
// Below this length the screen stroke direction falls back to (1, 0).
const float k_min_direction_length = 1e-6;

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

// Farthest a stroke of a block can ink from the block centre, in pixels: the offset
// (|p (2.5 + u1) + s (u2 - 0.5) 2| < 3.5 + 1), half the stroke length and the half width.
float stroke_reach(float stroke_length) {
    return 4.5 + 0.5 * stroke_length + k_stroke_half_width;
}

// Centre offset of stroke k (0, 1, 2) of block (bx, by) from the block centre, in pixels; s is
// the unit screen direction. offset_0 = 0; with p = (-s.y, s.x),
// u1 = hash01(bx, by, seed + 2k), u2 = hash01(bx, by, seed + 2k + 1):
// offset_1 = p (2.5 + u1) + s (u2 - 0.5) 2, offset_2 = -p (2.5 + u1) + s (u2 - 0.5) 2.
vec2 stroke_offset(int k, vec2 s, uint bx, uint by, uint seed) {
    if (k == 0) {
        return vec2(0.0);
    }
    vec2 p = vec2(-s.y, s.x);
    float u1 = hash01(bx, by, seed + 2u * uint(k));
    float u2 = hash01(bx, by, seed + 2u * uint(k) + 1u);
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
