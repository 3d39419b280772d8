#include "host/cpu_reference/marching.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace hf::render {

namespace {

glm::dvec3 point_at(const Ray& ray, double t) { return ray.origin + ray.direction * t; }

bool is_number(double x) { return !std::isnan(x); }

/// The interval that says nothing, (-inf, +inf).
bool is_unknown(const hf::Interval& bounds) {
    return std::isinf(bounds.lo) && std::isinf(bounds.hi) && bounds.lo < 0.0 && bounds.hi > 0.0;
}

/// Forward depth of `p` from the plane (orthographic) or point (perspective) the rays start
/// at: the ray parameter times dot(v, forward).
double forward_depth(const Camera& camera, const glm::dvec3& p) {
    if (camera.perspective_) {
        return glm::dot(p - camera.eye_, camera.forward_);
    }
    return glm::dot(p - camera.centre_, camera.forward_) + camera.start_back_;
}

} // namespace

bool tile_box(const Camera& camera, double x0, double y0, double x1, double y1, double sa,
              double sb, double pad, glm::dvec3& lo, glm::dvec3& hi) {
    lo = glm::dvec3(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (int corner = 0; corner < 4; ++corner) {
        const Ray ray = camera.ray_at((corner & 1) != 0 ? x1 : x0, (corner & 2) != 0 ? y1 : y0);
        const double scale = 1.0 / glm::dot(ray.direction, camera.forward_);
        for (double s : {sa, sb}) {
            const glm::dvec3 p = point_at(ray, s * scale);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    lo = glm::max(lo - pad, camera.box_min_ - pad);
    hi = glm::min(hi + pad, camera.box_max_ + pad);
    return lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z;
}

void box_depth_range(const Camera& camera, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 q((corner & 1) != 0 ? camera.box_max_.x : camera.box_min_.x,
                           (corner & 2) != 0 ? camera.box_max_.y : camera.box_min_.y,
                           (corner & 4) != 0 ? camera.box_max_.z : camera.box_min_.z);
        const double s = forward_depth(camera, q);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
    lo = std::max(lo, 0.0);
}

MarchSettings make_march_settings(const RenderOptions& options, const Camera& camera) {
    MarchSettings settings;
    settings.marching = options.marching;
    settings.lipschitz = options.lipschitz;
    settings.h = std::ldexp(camera.diagonal_, -k_grid_log2);
    settings.pad = std::ldexp(camera.diagonal_, -k_box_pad_log2);
    settings.tile_level = tile_level_for(camera, settings.h);
    return settings;
}

int tile_level_for(const Camera& camera, double h) {
    double width = k_tile_size * camera.pixel_size_;
    if (camera.perspective_) {
        const double distance = glm::length(camera.centre_ - camera.eye_);
        width = k_tile_size * 2.0 * camera.tan_half_fov_ / camera.height_ * distance;
    }
    if (!(width > 0.0) || !(h > 0.0)) {
        return 0;
    }
    // A quarter of the tile's width: finer depth slabs keep shrinking the boxes a little, and
    // the tile's rays then start closer to the surface.
    const double level = std::round(std::log2(width / h)) - 2.0;
    return static_cast<int>(std::clamp(level, 0.0, static_cast<double>(k_top_level - 1)));
}

double field(hf::Evaluator& f, const glm::dvec3& p) { return f.sign_value(p); }

hf::Interval field_interval(hf::Evaluator& f, const glm::dvec3& lo, const glm::dvec3& hi) {
    return f.sign_interval(lo, hi);
}

double lipschitz_step(double f, const MarchSettings& settings) {
    if (!is_number(f)) {
        return settings.h;
    }
    return std::max(std::abs(f) / settings.lipschitz, settings.h);
}

int grid_steps(double t0, double t1, double h) {
    return std::max(0, static_cast<int>(std::ceil((t1 - t0) / h)));
}

double grid_point(double t0, double t1, double h, int k) { return std::min(t0 + k * h, t1); }

int segment_level(int k) {
    if (k == 0) {
        return k_top_level;
    }
    return std::min(std::countr_zero(static_cast<unsigned>(k)), k_top_level);
}

void segment_box(const glm::dvec3& a, const glm::dvec3& b, double pad, glm::dvec3& lo,
                 glm::dvec3& hi) {
    lo = glm::min(a, b) - pad;
    hi = glm::max(a, b) + pad;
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

namespace {

/// The answer once grid point k is the first inside: a cut hit at k = 0, else bisected from the
/// grid point before.
void grid_hit(hf::Evaluator& f, const Ray& ray, double t0, double t1, double h, int k,
              MarchResult& result) {
    result.hit = true;
    if (k == 0) {
        result.cut = true;
        result.t = t0;
        return;
    }
    result.t =
        bisect_hit(f, ray, grid_point(t0, t1, h, k - 1), grid_point(t0, t1, h, k), result.steps);
}

} // namespace

MarchResult march_dense(hf::Evaluator& f, const Ray& ray, double t0, double t1,
                        const MarchSettings& settings) {
    MarchResult result;
    const int steps = grid_steps(t0, t1, settings.h);
    for (int k = 0; k <= steps; ++k) {
        ++result.steps;
        if (field(f, point_at(ray, grid_point(t0, t1, settings.h, k))) >= 0.0) {
            grid_hit(f, ray, t0, t1, settings.h, k, result);
            return result;
        }
    }
    return result;
}

MarchResult march_interval(hf::Evaluator& f, const Ray& ray, double t0, double t1, int start,
                           const MarchSettings& settings) {
    MarchResult result;
    const double h = settings.h;
    const int steps = grid_steps(t0, t1, h);
    int k = start;
    int level = segment_level(k);
    while (k <= steps) {
        if (level <= k_point_level) {
            ++result.steps;
            if (field(f, point_at(ray, grid_point(t0, t1, h, k))) >= 0.0) {
                grid_hit(f, ray, t0, t1, h, k, result);
                return result;
            }
            ++k;
            level = segment_level(k);
            continue;
        }
        // Segment of grid points k .. last.
        const int last = std::min(k + (1 << level) - 1, steps);
        glm::dvec3 lo;
        glm::dvec3 hi;
        segment_box(point_at(ray, grid_point(t0, t1, h, k)),
                    point_at(ray, grid_point(t0, t1, h, last)), settings.pad, lo, hi);
        ++result.intervals;
        const hf::Interval bounds = field_interval(f, lo, hi);
        if (bounds.hi < 0.0) {
            k += 1 << level;
            level = segment_level(k);
        } else if (bounds.lo >= 0.0 || is_unknown(bounds)) {
            // Every point that does not fail is inside: test the first. Or nothing is known:
            // test the first point and climb again from there rather than halve down to it.
            level = 0;
        } else {
            --level;
        }
    }
    return result;
}

MarchResult march_lipschitz(hf::Evaluator& f, const Ray& ray, double t0, double t1,
                            const MarchSettings& settings) {
    MarchResult result;
    double t = t0;
    double ft = f.value(point_at(ray, t));
    result.steps = 1;
    if (ft >= 0.0) {
        result.hit = true;
        result.cut = true;
        result.t = t0;
        return result;
    }
    while (t < t1 && result.steps < k_max_steps) {
        double t_next = std::min(t + lipschitz_step(ft, settings), t1);
        double f_next = f.value(point_at(ray, t_next));
        ++result.steps;
        if (f_next >= 0.0) {
            result.hit = true;
            result.t = bisect_hit(f, ray, t, t_next, result.steps);
            return result;
        }
        t = t_next;
        ft = f_next;
    }
    return result;
}

TileBound tile_bound(hf::Evaluator& f, const Camera& camera, const MarchSettings& settings, int tx,
                     int ty) {
    TileBound bound;
    const double x0 = static_cast<double>(k_tile_size * tx);
    const double y0 = static_cast<double>(k_tile_size * ty);
    const double x1 = std::min(x0 + k_tile_size, static_cast<double>(camera.width_));
    const double y1 = std::min(y0 + k_tile_size, static_cast<double>(camera.height_));
    double s_lo = 0.0;
    double s_hi = 0.0;
    box_depth_range(camera, s_lo, s_hi);
    const double h = settings.h;
    // At least one segment, also for a bbox without depth.
    const int steps = std::max(grid_steps(s_lo, s_hi, h), 1);
    int k = 0;
    int level = k_top_level;
    while (k < steps) {
        // The depths [s_k, s_(k + 2^level)].
        glm::dvec3 lo;
        glm::dvec3 hi;
        const bool inside_bbox =
            tile_box(camera, x0, y0, x1, y1, grid_point(s_lo, s_hi, h, k),
                     grid_point(s_lo, s_hi, h, k + (1 << level)), settings.pad, lo, hi);
        hf::Interval bounds{-1.0, -1.0};
        if (inside_bbox) {
            ++bound.intervals;
            bounds = field_interval(f, lo, hi);
        }
        if (bounds.hi < 0.0) {
            k += 1 << level;
            level = segment_level(k);
        } else if (level > settings.tile_level && bounds.lo < 0.0 && !is_unknown(bounds)) {
            --level;
        } else {
            bound.depth = grid_point(s_lo, s_hi, h, k);
            return bound;
        }
    }
    bound.empty = true;
    bound.depth = s_hi;
    return bound;
}

int tile_start_index(const Camera& camera, const Ray& ray, double t0, double t1,
                     const TileBound& bound, double h) {
    const int steps = grid_steps(t0, t1, h);
    if (bound.empty) {
        return steps + 1;
    }
    const double t = bound.depth / glm::dot(ray.direction, camera.forward_);
    const double k = std::floor((t - t0) / h);
    return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(steps + 1)));
}

} // namespace hf::render
