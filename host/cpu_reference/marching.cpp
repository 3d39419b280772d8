#include "host/cpu_reference/marching.hpp"

#include <algorithm>
#include <cmath>

namespace hf::render {

namespace {

glm::dvec3 point_at(const Ray& ray, double t) { return ray.origin + ray.direction * t; }

bool is_number(double x) { return !std::isnan(x); }

} // namespace

MarchSettings make_march_settings(const RenderOptions& options, double diagonal) {
    MarchSettings settings;
    settings.marching = options.marching;
    settings.lipschitz = options.lipschitz;
    settings.h_min = diagonal / 4096.0;
    settings.h_max = diagonal / 128.0;
    return settings;
}

double field(hf::Evaluator& f, const glm::dvec3& p) { return f.value(p); }

double adaptive_step(double f, double g, const MarchSettings& settings) {
    if (!is_number(f)) {
        return settings.h_min;
    }
    if (g > 0.0) {
        return std::clamp(0.5 * std::abs(f) / g, settings.h_min, settings.h_max);
    }
    return settings.h_max;
}

double lipschitz_step(double f, const MarchSettings& settings) {
    if (!is_number(f)) {
        return settings.h_min;
    }
    return std::max(std::abs(f) / settings.lipschitz, settings.h_min);
}

double bisect_hit(hf::Evaluator& f, const Ray& ray, double lo, double hi, int& steps) {
    for (int i = 0; i < k_bisections; ++i) {
        double m = 0.5 * (lo + hi);
        ++steps;
        if (field(f, point_at(ray, m)) >= 0.0) {
            hi = m;
        } else {
            lo = m;
        }
    }
    return hi;
}

MarchResult march_ray(hf::Evaluator& f, const Ray& ray, double t0, double t1,
                      const MarchSettings& settings) {
    MarchResult result;
    double t = t0;
    double ft = field(f, point_at(ray, t));
    result.steps = 1;
    if (ft >= 0.0) {
        result.hit = true;
        result.cut = true;
        result.t = t0;
        return result;
    }
    double g = 0.0;
    while (t < t1 && result.steps < k_max_steps) {
        double h = (settings.marching == Marching::Lipschitz) ? lipschitz_step(ft, settings)
                                                              : adaptive_step(ft, g, settings);
        double t_next = std::min(t + h, t1);
        double f_next = field(f, point_at(ray, t_next));
        ++result.steps;
        if (f_next >= 0.0) {
            result.hit = true;
            result.t = bisect_hit(f, ray, t, t_next, result.steps);
            return result;
        }
        if (is_number(f_next) && is_number(ft)) {
            g = std::max(g, std::abs(f_next - ft) / (t_next - t));
        }
        t = t_next;
        ft = f_next;
    }
    return result;
}

} // namespace hf::render
