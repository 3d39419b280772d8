// The grid, the boxes and the step sizes of the search for the first t with f >= 0 along a ray
// (docs/rendering.md, "Marching"). C++ twin: host/cpu_reference/marching.hpp / marching.cpp.
// The loops themselves (march_interval, march_dense, march_lipschitz, bisect_hit and tile_bound
// there) are trace_ray in trace.frag, where every field evaluation of a ray or a tile shares one
// hf_model call and one hf_model_interval call. Needs camera.glsl.

// Most field evaluations of the Lipschitz stepping of one ray (the start evaluation included).
const int k_max_steps = 8192;
// Bisections of the last grid step once the sign changed (h / 64, about the float resolution
// of a ray parameter).
const int k_bisections = 6;
// Coarsest level of the descent: a segment of 2^k_top_level grid steps covers a whole ray.
const int k_top_level = 12;
// Segments of at most 2^k_point_level grid points are evaluated point by point.
const int k_point_level = 1;
// Tiles of the tile pass are k_tile_size x k_tile_size pixels.
const int k_tile_size = 4;

// u_marching: the values of enum class Marching.
const int k_marching_interval = 0;
const int k_marching_lipschitz = 1;
const int k_marching_dense = 2;

// Step sizes and the marching method of one render (struct MarchSettings).
uniform int u_marching;
uniform float u_lipschitz;
uniform float u_h;   // grid step D / 4096 (the Lipschitz stepping's h_min)
uniform float u_pad; // box widening D / 2^20
uniform int u_tile_level;
// Range of forward depths over the bbox corners (the tile descent's grid runs over it).
uniform float u_depth_lo;
uniform float u_depth_hi;

// The paper's step max(|f| / L, h); h when f failed (f_ok false).
float lipschitz_step(float f, bool f_ok) {
    if (!f_ok) {
        return u_h;
    }
    return max(abs(f) / u_lipschitz, u_h);
}

// Number K of grid steps of [t0, t1]: ceil((t1 - t0) / h); grid points t_k, k = 0 .. K.
int grid_steps(float t0, float t1) {
    return max(0, int(ceil((t1 - t0) / u_h)));
}

// Grid point t_k = min(t0 + k h, t1).
float grid_point(float t0, float t1, int k) {
    return min(t0 + float(k) * u_h, t1);
}

// min(trailing zero bits of k, k_top_level); k_top_level for k = 0.
int segment_level(int k) {
    return k == 0 ? k_top_level : min(findLSB(k), k_top_level);
}

// The interval that says nothing, (-inf, +inf).
bool is_unknown(vec2 bounds) {
    return isinf(bounds.x) && isinf(bounds.y) && bounds.x < 0.0 && bounds.y > 0.0;
}

// The box around the points a and b, widened by u_pad on every side.
void segment_box(vec3 a, vec3 b, out vec3 lo, out vec3 hi) {
    lo = min(a, b) - u_pad;
    hi = max(a, b) + u_pad;
}

// The box around every point of the bbox that a ray of the image rectangle [x0, x1] x [y0, y1]
// (pixel units) reaches at forward depth in [sa, sb], widened by u_pad and cut down to the
// widened bbox; false when nothing of the bbox is left.
bool tile_box(vec2 from, vec2 to, float sa, float sb, out vec3 lo, out vec3 hi) {
    lo = vec3(uintBitsToFloat(0x7F800000u));
    hi = -lo;
    for (int corner = 0; corner < 4; ++corner) {
        Ray ray = ray_at((corner & 1) != 0 ? to.x : from.x, (corner & 2) != 0 ? to.y : from.y);
        float scale = 1.0 / dot(ray.direction, u_forward);
        vec3 a = ray.origin + ray.direction * (sa * scale);
        vec3 b = ray.origin + ray.direction * (sb * scale);
        lo = min(lo, min(a, b));
        hi = max(hi, max(a, b));
    }
    lo = max(lo - u_pad, u_box_min - u_pad);
    hi = min(hi + u_pad, u_box_max + u_pad);
    return all(lessThanEqual(lo, hi));
}

// First grid index of a ray clipped to [t0, t1] that the tile bound (depth, empty) leaves to
// test: floor((t - t0) / h) clamped to [0, K + 1], t the ray parameter at that forward depth.
int tile_start_index(Ray ray, float t0, float t1, float depth, bool empty) {
    int steps = grid_steps(t0, t1);
    if (empty) {
        return steps + 1;
    }
    float t = depth / dot(ray.direction, u_forward);
    return int(clamp(floor((t - t0) / u_h), 0.0, float(steps + 1)));
}
