// The line pass of the GPU renderer (--lines contour), three draws into R32F targets:
// stage 0 writes each pixel's edge_flags (as a float) to the W x H flags target; stage 2
// writes 1 to the ceil(W/8) x ceil(H/8) flag-tile target where a pixel of tile (tx, ty) has
// flags; stage 1 writes 1 where pixel (i, j) is on a contour or crease line, else 0
// (docs/rendering.md, "Lines"), reading the flags of its neighbourhood. So each pixel's flags
// are computed once, not once for every pixel within reach of it (21 at --line-width 2), and
// the pixels with no flag tile within reach (most of the image) skip the search.
// Compiled after "#version 450", the stage's "const int k_stage = <stage>;", and camera and
// edges.glsl: one program per stage, since llvmpipe runs every side of a branch (masked), so a
// stage chosen by a uniform would pay for the code of all three. C++ twin:
// host/cpu_reference/edges.cpp (edge_flags, is_line_pixel).

// The pixel pass's surface target: (n, t) per pixel, t < 0 for a miss.
layout(binding = 0) uniform sampler2D u_surface;

// The flags target (stages 1 and 2) and the flag-tile target (stage 1).
layout(binding = 1) uniform sampler2D u_flags;
layout(binding = 2) uniform sampler2D u_flag_tiles;

const int k_stage_flags = 0;
const int k_stage_mask = 1;
const int k_stage_flag_tiles = 2;
// Side of a flag tile in pixels.
const int k_flag_tile_size = 8;

// The image pixel of the targets' texel (0, 0) (trace.frag's u_origin). The draws work in
// target texels; a window's edges are the image's or lie beyond what its kept pixels read.
uniform ivec2 u_origin;

layout(location = 0) out float o_line;

bool inside_target(ivec2 q) {
    ivec2 size = textureSize(u_surface, 0);
    return q.x >= 0 && q.y >= 0 && q.x < size.x && q.y < size.y;
}

Surfel surfel_at(ivec2 q) {
    return surfel_from_texel(texelFetch(u_surface, q, 0), q.x + u_origin.x, q.y + u_origin.y);
}

// 4-neighbour k of a pixel: +x, -x, +y, -y.
ivec2 neighbour_step(int k) {
    return (k < 2) ? ivec2(k == 0 ? 1 : -1, 0) : ivec2(0, k == 2 ? 1 : -1);
}

// What pixel a owns of the edges to its 4-neighbours inside the image: contour_bit(k) and
// crease_bit(k) per neighbour k, and k_edge_crease_centre where an axis has no crease to either
// neighbour but one through a.
int edge_flags(ivec2 a) {
    Surfel sa = surfel_at(a);
    if (!sa.hit) {
        return 0;
    }
    int flags = 0;
    for (int axis = 0; axis < 2; ++axis) {
        ivec2 step = neighbour_step(2 * axis);
        bool has_plus = inside_target(a + step);
        bool has_minus = inside_target(a - step);
        Surfel plus = surfel_at(has_plus ? a + step : a);
        Surfel minus = surfel_at(has_minus ? a - step : a);
        int edge_plus = has_plus ? pair_edge(sa, plus) : 0;
        int edge_minus = has_minus ? pair_edge(sa, minus) : 0;
        flags |= edge_bits(2 * axis, edge_plus) | edge_bits(2 * axis + 1, edge_minus);
        if (edge_plus != k_edge_crease && edge_minus != k_edge_crease && has_plus && has_minus &&
            crease_through(sa, minus, plus)) {
            flags |= k_edge_crease_centre;
        }
    }
    return flags;
}

// Whether tile (tx, ty) of k_flag_tile_size pixels holds a pixel with edge flags.
bool tile_has_flags(ivec2 tile) {
    ivec2 q = tile * k_flag_tile_size;
    for (int dy = 0; dy < k_flag_tile_size; ++dy) {
        for (int dx = 0; dx < k_flag_tile_size; ++dx) {
            ivec2 a = q + ivec2(dx, dy);
            if (inside_target(a) && texelFetch(u_flags, a, 0).x != 0.0) {
                return true;
            }
        }
    }
    return false;
}

// Whether a flag tile within `reach` pixels of p (along each axis) holds a pixel with flags.
bool flags_within(ivec2 p, int reach) {
    ivec2 last = textureSize(u_flag_tiles, 0) - 1;
    ivec2 from = clamp((p - reach) / k_flag_tile_size, ivec2(0), last);
    ivec2 to = clamp((p + reach) / k_flag_tile_size, ivec2(0), last);
    for (int ty = from.y; ty <= to.y; ++ty) {
        for (int tx = from.x; tx <= to.x; ++tx) {
            if (texelFetch(u_flag_tiles, ivec2(tx, ty), 0).x != 0.0) {
                return true;
            }
        }
    }
    return false;
}

// The largest dx >= 0 with float(dx * dx + dy * dy) < r2 (is_line_pixel's test), -1 where
// there is none: is_line_pixel's rows visit only the offsets of the disc, since llvmpipe runs a
// loop body it skips with `continue` too (masked), and the square has more than twice as many.
int disc_half_width(int dy, float r2) {
    int m = -1;
    while (float((m + 1) * (m + 1) + dy * dy) < r2) {
        ++m;
    }
    return m;
}

// Pixel p is on a line when it hit and some pixel a of one surface with p (p itself, or one
// without a depth break to p) owns an edge near p: a contour whose site (the midpoint of the
// pixel edge between a and its neighbour) is closer than w to p's centre, a crease whose site
// is closer than w / 2, or a crease through a whose centre is closer than w / 2 + 0.5
// (w = u_line_width). So a contour line is w pixels across on the near side, a crease w
// pixels centred on it (w + 1 through pixels).
bool is_line_pixel(ivec2 p) {
    Surfel sp = surfel_at(p);
    if (!sp.hit) {
        return false;
    }
    float w = u_line_width;
    int reach = int(ceil(w + 0.5));
    if (!flags_within(p, reach)) {
        return false;
    }
    float owner_r2 = (w + 0.5) * (w + 0.5);
    for (int dy = -reach; dy <= reach; ++dy) {
        int half_width = disc_half_width(dy, owner_r2);
        for (int dx = -half_width; dx <= half_width; ++dx) {
            ivec2 a = p + ivec2(dx, dy);
            float d2 = float(dx * dx + dy * dy);
            if (d2 >= owner_r2 || !inside_target(a)) {
                continue;
            }
            int flags = int(texelFetch(u_flags, a, 0).x);
            if (flags == 0) {
                continue;
            }
            bool owned = (flags & k_edge_crease_centre) != 0 && d2 < (0.5 * w + 0.5) * (0.5 * w + 0.5);
            for (int k = 0; k < 4; ++k) {
                vec2 site = vec2(a) + 0.5 * vec2(neighbour_step(k));
                vec2 offset = vec2(p) - site;
                float s2 = dot(offset, offset);
                owned = owned || ((flags & contour_bit(k)) != 0 && s2 < w * w) ||
                        ((flags & crease_bit(k)) != 0 && s2 < 0.25 * w * w);
            }
            if (owned && (d2 == 0.0 || !depth_break(sp, surfel_at(a), sqrt(d2)))) {
                return true;
            }
        }
    }
    return false;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (k_stage == k_stage_flags) {
        o_line = float(edge_flags(p));
    } else if (k_stage == k_stage_flag_tiles) {
        o_line = tile_has_flags(p) ? 1.0 : 0.0;
    } else {
        o_line = is_line_pixel(p) ? 1.0 : 0.0;
    }
}
