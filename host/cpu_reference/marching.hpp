#pragma once
// Finding the first t with f >= 0 along a ray (docs/rendering.md, "Marching"): the default
// interval descent over the fixed grid of the dense reference, the tile bounds that start it,
// the dense reference itself and the paper's Lipschitz stepping.
// Shader counterpart: glsl/render/marching.glsl (step sizes, grid, boxes) and trace.frag (the
// loops, which there share one hf_model and one hf_model_interval call).

#include <glm/vec3.hpp>

#include "hf2glsl/evaluator.hpp"
#include "host/render/camera.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Most field evaluations of the stepping loop of one ray (the start evaluation included).
inline constexpr int k_max_steps = 8192;
/// Bisections of the last grid step once the sign changed: h / 64 = D / 262144, about the
/// float resolution of a ray parameter on the GPU.
inline constexpr int k_bisections = 6;
/// The grid step h is D / 2^k_grid_log2 (D the bbox diagonal): D / 4096.
inline constexpr int k_grid_log2 = 12;
/// Coarsest level of the descent: a segment of 2^k_top_level grid steps covers a whole ray.
inline constexpr int k_top_level = k_grid_log2;
/// Segments of at most 2^k_point_level grid points are evaluated point by point rather than
/// halved further (a point costs less than an interval).
inline constexpr int k_point_level = 1;
/// Tiles of the tile pass are k_tile_size x k_tile_size pixels.
inline constexpr int k_tile_size = 4;
/// Boxes given to the interval evaluator are widened by D / 2^k_box_pad_log2 on every side, so
/// that rounding of the points a box stands for never puts one outside it.
inline constexpr int k_box_pad_log2 = 20;

/// Step sizes and the marching method of one render.
struct MarchSettings {
    Marching marching = Marching::Interval;
    double lipschitz = 1;
    double h = 0;   ///< grid step D / 4096 (the Lipschitz stepping's h_min)
    double pad = 0; ///< box widening D / 2^20
    /// Level at which the tile descent stops: segments of 2^tile_level grid steps, about a
    /// quarter of a tile's width (tile_level_for).
    int tile_level = 0;
};

/// The settings for the options' marching and camera.
MarchSettings make_march_settings(const RenderOptions& options, const Camera& camera);

/// Level of the tile descent for `camera`: round(log2(w / h)) - 2 clamped to
/// [0, k_top_level - 1], w the width of a tile (orthographic: k_tile_size pixels; perspective:
/// at the bbox centre).
int tile_level_for(const Camera& camera, double h);

/// Where a ray found the solid.
struct MarchResult {
    bool hit = false;
    /// The ray was already inside at t0 (the bbox cuts the solid there).
    bool cut = false;
    double t = 0;
    /// Field evaluations at points along the ray (grid points or steps, and bisections).
    int steps = 0;
    /// Interval evaluations over boxes along the ray.
    int intervals = 0;
};

/// What the tile pass proved for one tile: no point of the bbox that a ray of the tile reaches
/// at forward depth below `depth` is inside (f >= 0); `empty`: no point at any depth is.
struct TileBound {
    bool empty = false;
    double depth = 0;
    /// Interval evaluations the tile's descent made.
    int intervals = 0;
};

/// The range [lo, hi] of forward depths over the bbox corners (the depth of a point is its ray
/// parameter times dot(v, forward): from the plane the orthographic rays start on, or from the
/// perspective eye), lo at least 0. The tile descent's grid runs over it.
void box_depth_range(const Camera& camera, double& lo, double& hi);

/// The box around every point of the bbox that a ray of the image rectangle [x0, x1] x [y0, y1]
/// (pixel units) reaches at forward depth in [sa, sb]: the corners of that frustum slice (a
/// convex set, so their box holds it), widened by `pad` and cut down to the widened bbox.
/// Returns false when nothing of the bbox is left. GLSL twin: marching.glsl's tile_box.
bool tile_box(const Camera& camera, double x0, double y0, double x1, double y1, double sa,
              double sb, double pad, glm::dvec3& lo, glm::dvec3& hi);

/// f at `p`, or while `f` is focused on a tile's tape a value with f's sign there
/// (Evaluator::sign_value): what the sign-only marching reads; NaN when the evaluation fails
/// (counts as outside: NaN >= 0 is false).
double field(hf::Evaluator& f, const glm::dvec3& p);

/// Bounds of f over the box [lo, hi], or of the focused tile's tape
/// (Evaluator::sign_interval): they decide f's sign where they exclude 0.
hf::Interval field_interval(hf::Evaluator& f, const glm::dvec3& lo, const glm::dvec3& hi);

/// The paper's step max(|f| / L, h); h when f failed.
double lipschitz_step(double f, const MarchSettings& settings);

/// Number K of grid steps of a ray clipped to [t0, t1]: ceil((t1 - t0) / h); the grid points
/// are t_k = min(t0 + k h, t1), k = 0 .. K.
int grid_steps(double t0, double t1, double h);

/// Grid point t_k (min(t0 + k h, t1)).
double grid_point(double t0, double t1, double h, int k);

/// Level a descent at grid index k may start at: min(trailing zero bits of k, k_top_level)
/// (k_top_level for k = 0); a segment at that level starting at k is aligned.
int segment_level(int k);

/// The axis-aligned box around the points a and b, widened by `pad` on every side.
void segment_box(const glm::dvec3& a, const glm::dvec3& b, double pad, glm::dvec3& lo,
                 glm::dvec3& hi);

/// Bisects [lo, hi] (f(lo) < 0 <= f(hi)) k_bisections times; returns the inside end.
double bisect_hit(hf::Evaluator& f, const Ray& ray, double lo, double hi, int& steps);

/// The dense reference: f at every grid point t_0, t_1, ..., t_K in order; the first with
/// f >= 0 is the hit (a cut hit at t_0, else bisected between it and the grid point before).
/// Slow (up to 4097 evaluations a ray): for tests and the benchmark.
MarchResult march_dense(hf::Evaluator& f, const Ray& ray, double t0, double t1,
                        const MarchSettings& settings);

/// The default: the first grid point with f >= 0, found by a binary descent over the grid from
/// index `start` (grid points before it are known to be outside): a segment of 2^l grid points
/// whose interval has hi < 0 is skipped whole, one with lo >= 0 has its first point evaluated,
/// any other is halved, and segments of at most 2^k_point_level points are evaluated point by
/// point. Returns what march_dense returns whenever the intervals are conservative.
MarchResult march_interval(hf::Evaluator& f, const Ray& ray, double t0, double t1, int start,
                           const MarchSettings& settings);

/// The paper's: steps max(|f| / L, h) from t0 until the sign changes (then bisects), t1 or
/// k_max_steps. The steps read f's value (Evaluator::value, never a focused tape's).
MarchResult march_lipschitz(hf::Evaluator& f, const Ray& ray, double t0, double t1,
                            const MarchSettings& settings);

/// The tile pass for tile (tx, ty) (pixels [4 tx, 4 tx + 4) x [4 ty, 4 ty + 4) within the
/// image): a descent over forward depth with boxes that hold every ray of the tile at that
/// depth range, down to settings.tile_level.
TileBound tile_bound(hf::Evaluator& f, const Camera& camera, const MarchSettings& settings, int tx,
                     int ty);

/// First grid index of the ray of image point (px, py), clipped to [t0, t1], that a tile bound
/// leaves to test: floor((depth t - t0) / h) clamped to [0, K + 1] (K + 1: nothing left, a
/// miss), where t is the ray parameter at forward depth `bound.depth`.
int tile_start_index(const Camera& camera, const Ray& ray, double t0, double t1,
                     const TileBound& bound, double h);

} // namespace hf::render
