#pragma once
// Light at a surface point (docs/rendering.md, "Shading quantities at a hit p").
// GLSL twin: glsl/render/lighting.glsl (same names, same order; the light positions are
// uniforms there).

#include <algorithm>
#include <array>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "host/render/camera.hpp"

namespace hf::render {

/// The sub light's share of what the main light leaves dark.
inline constexpr double k_sub_light_weight = 0.5;

/// The two point lights of a render in world coordinates.
struct Lights {
    glm::dvec3 main{0.0};
    bool has_sub = false;
    glm::dvec3 sub{0.0};
};

/// A light given in the view frame around the centre, in world coordinates:
/// c + right Lx + up Ly + back Lz.
inline glm::dvec3 light_world(const Camera& camera, const std::array<double, 3>& light) {
    return camera.centre_ + camera.right_ * light[0] + camera.up_ * light[1] +
           camera.back_ * light[2];
}

/// The lights of `options` placed by `camera`.
inline Lights make_lights(const Camera& camera, const RenderOptions& options) {
    Lights lights;
    lights.main = light_world(camera, options.light);
    if (options.sub_light) {
        lights.has_sub = true;
        lights.sub = light_world(camera, *options.sub_light);
    }
    return lights;
}

/// max(0, cos) between the unit normal `n` and the direction from `p` to the point light `l`.
inline double lambert(const glm::dvec3& n, const glm::dvec3& p, const glm::dvec3& l) {
    return std::max(0.0, glm::dot(n, glm::normalize(l - p)));
}

/// E in [0, 1] at point `p` with unit outward normal `n`: E_main without a sub light, else
/// E_main + (1 - E_main) * 0.5 * E_sub.
inline double light_intensity(const glm::dvec3& n, const glm::dvec3& p, const Lights& lights) {
    double e_main = lambert(n, p, lights.main);
    if (!lights.has_sub) {
        return e_main;
    }
    double e_sub = lambert(n, p, lights.sub);
    return e_main + (1.0 - e_main) * k_sub_light_weight * e_sub;
}

} // namespace hf::render
