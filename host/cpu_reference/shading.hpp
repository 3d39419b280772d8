#pragma once
// Shading quantities at a hit (docs/rendering.md): gradient, outward normal, silhouette test and
// light, and the whole path of one ray from image point to shaded sample.
// Shader counterpart: glsl/render/shading.glsl.

#include "hf2glsl/evaluator.hpp"
#include "host/cpu_reference/marching.hpp"
#include "host/render/camera.hpp"
#include "host/render/lighting.hpp"
#include "host/render/render_options.hpp"

namespace hf::render {

/// What every ray of one render shares.
struct RenderSetup {
    explicit RenderSetup(const RenderOptions& options);

    RenderOptions options_;
    Camera camera_;
    Lights lights_;
    MarchSettings march_;
    /// Central-difference step e = D * 2^-13.
    double gradient_step_ = 0;
    /// StrokeAnchor::Surface: side of the particle cells,
    /// k_particle_pixels D / (sqrt(3) max(W, H) zoom).
    double particle_size_ = 0;
    /// StrokeDirection::Form: the unit screen direction of options_.hatch_angle.
    glm::dvec2 hatch_{1.0, 0.0};
};

/// One ray's answer.
struct RaySample {
    bool hit = false;
    bool cut = false;
    /// Hit point, ray direction and unit outward normal.
    glm::dvec3 p{0.0};
    glm::dvec3 v{0.0, 0.0, -1.0};
    glm::dvec3 n{0.0, 0.0, 1.0};
    /// Light E in [0, 1] at the hit.
    double e = 0;
    bool silhouette = false;
    /// Ray parameter of the hit (t of o + t v).
    double t = 0;
    /// Field evaluations of the marching (docs: "steps").
    int steps = 0;
    /// Interval evaluations of the marching.
    int intervals = 0;
};

/// grad f at `p` by central differences with step `e` (six evaluations); NaN components when
/// an evaluation fails.
glm::dvec3 field_gradient(hf::Evaluator& f, const glm::dvec3& p, double e);

/// Outward unit normal -normalize(grad); -v when the gradient is zero or failed.
glm::dvec3 surface_normal(const glm::dvec3& grad, const glm::dvec3& v);

/// |dot(n, v)| < threshold.
bool is_silhouette(const glm::dvec3& n, const glm::dvec3& v, double threshold);

/// Marches `ray` over [t0, t1] with setup's method (march_interval from the start index that
/// `tile` leaves, march_dense or march_lipschitz).
MarchResult march(hf::Evaluator& f, const RenderSetup& setup, const Ray& ray, double t0, double t1,
                  const TileBound* tile);

/// Casts, clips, marches and shades the ray of image point (px, py). `tile` is the tile
/// pass's bound for the tile holding (px, py) (interval marching; nullptr: start at t0).
RaySample trace_ray(hf::Evaluator& f, const RenderSetup& setup, double px, double py,
                    const TileBound* tile = nullptr);

} // namespace hf::render
