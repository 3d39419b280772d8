// Contour and crease lines (docs/rendering.md, "Lines"): what the pixel pass leaves of each
// pixel's hit (the surface target: unit outward normal, ray parameter t; t < 0 for a miss), and
// the rules that decide where two neighbouring pixels are not one smooth surface. The loops
// over neighbours are in lines.frag. C++ twin: host/cpu_reference/edges.hpp / edges.cpp.
// Needs camera.glsl.

// Width of the lines in pixels.
uniform float u_line_width;
// cos(--crease-angle).
uniform float u_cos_crease;

// Two hits a pixel distance d apart are not one surface when either lies farther than
// k_depth_break * d footprints from the other's tangent plane.
const float k_depth_break = 3.0;

// What a pixel owns of the edge to a neighbour (pair_edge): the near side of a contour, or
// either side of a crease.
const int k_edge_contour = 1;
const int k_edge_crease = 2;
// The flags of a pixel (lines.frag's edge_flags): bit k for a contour to neighbour k (+x, -x,
// +y, -y), bit 4 + k for a crease, and k_edge_crease_centre for a crease through the pixel
// (its two neighbours along an axis differ by more than the crease angle while neither differs
// that much from it: the pixel's gradient straddles the crease, its normal lies between).
const int k_edge_crease_centre = 256;

int contour_bit(int k) {
    return 1 << k;
}

int crease_bit(int k) {
    return 1 << (4 + k);
}

// The flag bits of pair_edge's answer `edge` for neighbour k.
int edge_bits(int k, int edge) {
    return edge == k_edge_contour ? contour_bit(k) : (edge == k_edge_crease ? crease_bit(k) : 0);
}

// One pixel's hit: point, unit outward normal, ray parameter and the size of a pixel there
// (model units).
struct Surfel {
    bool hit;
    vec3 p;
    vec3 n;
    float t;
    float footprint;
};

// Width in model units of one pixel at ray parameter t: the pixel size (orthographic), or t
// times the angle of a pixel (perspective).
float pixel_footprint(float t) {
    return u_perspective ? t * 2.0 * u_tan_half_fov / float(u_height) : u_pixel_size;
}

// The surfel of pixel (i, j) from its surface texel (n, t).
Surfel surfel_from_texel(vec4 texel, int i, int j) {
    Surfel s;
    s.hit = texel.w >= 0.0;
    s.n = texel.xyz;
    s.t = texel.w;
    Ray ray = ray_at(float(i) + 0.5, float(j) + 0.5);
    s.p = ray.origin + ray.direction * max(s.t, 0.0);
    s.footprint = pixel_footprint(max(s.t, 0.0));
    return s;
}

// Whether hits a and b, `distance` pixels apart, are not one surface: one lies farther than
// k_depth_break * distance footprints from the other's tangent plane.
bool depth_break(Surfel a, Surfel b, float distance) {
    vec3 d = b.p - a.p;
    float gap = max(abs(dot(d, a.n)), abs(dot(d, b.n)));
    return gap > k_depth_break * distance * max(a.footprint, b.footprint);
}

// What pixel a owns of the edge between it and its 4-neighbour b: a contour when a hit and b
// missed, or when they are not one surface and a is the nearer; a crease when they are one
// surface and their normals differ by more than the crease angle; else nothing.
int pair_edge(Surfel a, Surfel b) {
    if (!a.hit) {
        return 0;
    }
    if (!b.hit) {
        return k_edge_contour;
    }
    if (depth_break(a, b, 1.0)) {
        return a.t < b.t ? k_edge_contour : 0;
    }
    return dot(a.n, b.n) < u_cos_crease ? k_edge_crease : 0;
}

// Whether pixel a, one surface with its neighbours m and p on either side along an axis, has a
// crease through it: the normals of m and p differ by more than the crease angle.
bool crease_through(Surfel a, Surfel m, Surfel p) {
    return a.hit && m.hit && p.hit && !depth_break(a, m, 1.0) && !depth_break(a, p, 1.0) &&
           dot(m.n, p.n) < u_cos_crease;
}
