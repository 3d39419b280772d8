#pragma once
// Finding the first t with f >= 0 along a ray (docs/rendering.md, "Marching").
// Shader counterpart: glsl/render/marching.glsl.

#include "hf2glsl/evaluator.hpp"
#include "host/render/camera.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// Most field evaluations of the stepping loop of one ray (the start evaluation included).
inline constexpr int k_max_steps = 8192;
/// Bisections of the last step once the sign changed.
inline constexpr int k_bisections = 12;

/// Step sizes and the marching method of one render.
struct MarchSettings {
    Marching marching = Marching::Adaptive;
    double lipschitz = 1;
    double h_min = 0; ///< D / 4096
    double h_max = 0; ///< D / 128 (adaptive only)
};

/// The settings for a bbox of diagonal `diagonal` and the options' marching.
MarchSettings make_march_settings(const RenderOptions& options, double diagonal);

/// Where a ray found the solid.
struct MarchResult {
    bool hit = false;
    /// The ray was already inside at t0 (the bbox cuts the solid there).
    bool cut = false;
    double t = 0;
    /// Field evaluations along the ray (start, steps and bisections).
    int steps = 0;
};

/// f at `p`; NaN when the evaluation fails (counts as outside: NaN >= 0 is false).
double field(hf::Evaluator& f, const glm::dvec3& p);

/// Adaptive step from the current value `f` and slope estimate `g`:
/// (g > 0) ? clamp(0.5 |f| / g, h_min, h_max) : h_max; h_min when f failed.
double adaptive_step(double f, double g, const MarchSettings& settings);

/// The paper's step max(|f| / L, h_min); h_min when f failed.
double lipschitz_step(double f, const MarchSettings& settings);

/// Bisects [lo, hi] (f(lo) < 0 <= f(hi)) k_bisections times; returns the inside end.
double bisect_hit(hf::Evaluator& f, const Ray& ray, double lo, double hi, int& steps);

/// Marches `ray` over [t0, t1]: cut hit at t0, else steps until the sign changes (then
/// bisects), t1 or k_max_steps.
MarchResult march_ray(hf::Evaluator& f, const Ray& ray, double t0, double t1,
                      const MarchSettings& settings);

} // namespace hf::render
