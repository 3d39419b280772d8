#include "host/cpu_reference/shading.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "host/render/stroke_rules.hpp"

namespace hf::render {

RenderSetup::RenderSetup(const RenderOptions& options)
    : options_(options), camera_(options), lights_(make_lights(camera_, options)),
      march_(make_march_settings(options, camera_)),
      gradient_step_(camera_.diagonal_ * std::ldexp(1.0, -13)),
      particle_size_(k_particle_pixels * camera_.diagonal_ /
                     (std::sqrt(3.0) *
                      static_cast<double>(std::max(options.width, options.height)) * options.zoom)),
      hatch_(hatch_screen_direction(options.hatch_angle)) {}

glm::dvec3 field_gradient(hf::Evaluator& f, const glm::dvec3& p, double e) {
    const std::array<glm::dvec3, 6> samples{
        p + glm::dvec3(e, 0.0, 0.0), p - glm::dvec3(e, 0.0, 0.0), p + glm::dvec3(0.0, e, 0.0),
        p - glm::dvec3(0.0, e, 0.0), p + glm::dvec3(0.0, 0.0, e), p - glm::dvec3(0.0, 0.0, e)};
    // The exact field's values (one pass over the tape for the six), also while `f` is focused
    // on a tile's tape for the marching.
    std::array<double, 6> v{};
    f.values(samples, v);
    return glm::dvec3(v[0] - v[1], v[2] - v[3], v[4] - v[5]) / (2.0 * e);
}

glm::dvec3 surface_normal(const glm::dvec3& grad, const glm::dvec3& v) {
    double len = glm::length(grad);
    if (std::isnan(len) || len == 0.0) {
        return -v;
    }
    return -grad / len;
}

bool is_silhouette(const glm::dvec3& n, const glm::dvec3& v, double threshold) {
    return std::abs(glm::dot(n, v)) < threshold;
}

MarchResult march(hf::Evaluator& f, const RenderSetup& setup, const Ray& ray, double t0, double t1,
                  const TileBound* tile) {
    const MarchSettings& settings = setup.march_;
    switch (settings.marching) {
    case Marching::Interval:
        return march_interval(
            f, ray, t0, t1,
            tile ? tile_start_index(setup.camera_, ray, t0, t1, *tile, settings.h) : 0, settings);
    case Marching::Dense:
        return march_dense(f, ray, t0, t1, settings);
    case Marching::Lipschitz:
        break;
    }
    return march_lipschitz(f, ray, t0, t1, settings);
}

RaySample trace_ray(hf::Evaluator& f, const RenderSetup& setup, double px, double py,
                    const TileBound* tile) {
    RaySample sample;
    Ray ray = setup.camera_.ray_at(px, py);
    sample.v = ray.direction;
    double t0 = 0.0;
    double t1 = 0.0;
    glm::dvec3 entry_normal(0.0);
    if (!clip_to_box(ray, setup.camera_.box_min_, setup.camera_.box_max_, t0, t1, entry_normal)) {
        return sample;
    }
    const MarchResult march = hf::render::march(f, setup, ray, t0, t1, tile);
    sample.steps = march.steps;
    sample.intervals = march.intervals;
    if (!march.hit) {
        return sample;
    }
    sample.hit = true;
    sample.cut = march.cut;
    sample.t = march.t;
    sample.p = ray.origin + ray.direction * march.t;
    sample.n = march.cut
                   ? entry_normal
                   : surface_normal(field_gradient(f, sample.p, setup.gradient_step_), sample.v);
    sample.silhouette = is_silhouette(sample.n, sample.v, setup.options_.threshold);
    sample.e = light_intensity(sample.n, sample.p, setup.lights_);
    return sample;
}

} // namespace hf::render
