// GLSL twin: glsl/render/camera.glsl.
#include "host/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace hf::render {

namespace {

constexpr double k_max_elevation = 89.9;

glm::dvec3 to_vec3(const std::array<double, 3>& a) { return glm::dvec3(a[0], a[1], a[2]); }

} // namespace

Camera::Camera(const RenderOptions& options)
    : width_(options.width), height_(options.height), box_min_(to_vec3(options.bbox.min)),
      box_max_(to_vec3(options.bbox.max)) {
    centre_ = (box_min_ + box_max_) * 0.5;
    diagonal_ = glm::length(box_max_ - box_min_);

    double azimuth = glm::radians(options.azimuth);
    double elevation =
        glm::radians(std::clamp(options.elevation, -k_max_elevation, k_max_elevation));
    back_ = glm::dvec3(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                       std::cos(azimuth) * std::cos(elevation));
    forward_ = -back_;
    right_ = glm::normalize(glm::cross(forward_, glm::dvec3(0.0, 1.0, 0.0)));
    up_ = glm::cross(right_, forward_);

    // Orthographic projection of the 8 corners around the centre.
    double r0 = std::numeric_limits<double>::infinity();
    double r1 = -r0;
    double u0 = r0;
    double u1 = -r0;
    double b = -r0;
    for (int corner = 0; corner < 8; ++corner) {
        glm::dvec3 q((corner & 1) != 0 ? box_max_.x : box_min_.x,
                     (corner & 2) != 0 ? box_max_.y : box_min_.y,
                     (corner & 4) != 0 ? box_max_.z : box_min_.z);
        glm::dvec3 d = q - centre_;
        r0 = std::min(r0, glm::dot(d, right_));
        r1 = std::max(r1, glm::dot(d, right_));
        u0 = std::min(u0, glm::dot(d, up_));
        u1 = std::max(u1, glm::dot(d, up_));
        b = std::max(b, glm::dot(d, back_));
    }
    double w = static_cast<double>(width_);
    double h = static_cast<double>(height_);
    pixel_size_ = std::max((r1 - r0) / w, (u1 - u0) / h) / options.zoom;
    left_ = (r0 + r1) * 0.5 + options.pan[0] - pixel_size_ * w * 0.5;
    top_ = (u0 + u1) * 0.5 + options.pan[1] + pixel_size_ * h * 0.5;
    start_back_ = b;

    if (options.perspective_fov) {
        perspective_ = true;
        double half_fov = glm::radians(*options.perspective_fov) * 0.5;
        tan_half_fov_ = std::tan(half_fov) / options.zoom;
        eye_ = centre_ + right_ * options.pan[0] + up_ * options.pan[1] +
               back_ * (diagonal_ * 0.5 / std::sin(half_fov));
    }
}

glm::dvec2 Camera::image_point(const glm::dvec3& q) const {
    if (perspective_) {
        glm::dvec3 d = q - eye_;
        double z = glm::dot(d, forward_);
        double aspect = static_cast<double>(width_) / static_cast<double>(height_);
        double a = glm::dot(d, right_) / z;
        double b = glm::dot(d, up_) / z;
        return glm::dvec2((a / (tan_half_fov_ * aspect) + 1.0) * 0.5 * static_cast<double>(width_),
                          (1.0 - b / tan_half_fov_) * 0.5 * static_cast<double>(height_));
    }
    glm::dvec3 d = q - centre_;
    return glm::dvec2((glm::dot(d, right_) - left_) / pixel_size_,
                      (top_ - glm::dot(d, up_)) / pixel_size_);
}

Ray Camera::ray_at(double px, double py) const {
    Ray ray;
    if (perspective_) {
        double aspect = static_cast<double>(width_) / static_cast<double>(height_);
        double a = (2.0 * px / static_cast<double>(width_) - 1.0) * tan_half_fov_ * aspect;
        double b = (1.0 - 2.0 * py / static_cast<double>(height_)) * tan_half_fov_;
        ray.origin = eye_;
        ray.direction = glm::normalize(forward_ + right_ * a + up_ * b);
        return ray;
    }
    ray.origin = centre_ + right_ * (left_ + px * pixel_size_) + up_ * (top_ - py * pixel_size_) +
                 back_ * start_back_;
    ray.direction = forward_;
    return ray;
}

bool clip_to_box(const Ray& ray, const glm::dvec3& box_min, const glm::dvec3& box_max, double& t0,
                 double& t1, glm::dvec3& entry_normal) {
    double t_near = -std::numeric_limits<double>::infinity();
    double t_far = std::numeric_limits<double>::infinity();
    entry_normal = -ray.direction;
    for (int axis = 0; axis < 3; ++axis) {
        double o = ray.origin[axis];
        double d = ray.direction[axis];
        if (d == 0.0) {
            // Parallel to this slab: inside it for every t, or never.
            if (o < box_min[axis] || o > box_max[axis]) {
                return false;
            }
            continue;
        }
        // Moving up the axis the ray enters through the min face (outward normal -e_axis).
        double t_enter = ((d > 0.0 ? box_min[axis] : box_max[axis]) - o) / d;
        double t_exit = ((d > 0.0 ? box_max[axis] : box_min[axis]) - o) / d;
        if (t_enter > t_near) {
            t_near = t_enter;
            entry_normal = glm::dvec3(0.0);
            entry_normal[axis] = (d > 0.0) ? -1.0 : 1.0;
        }
        t_far = std::min(t_far, t_exit);
    }
    if (t_near < 0.0) {
        // The origin is inside the box.
        t_near = 0.0;
        entry_normal = -ray.direction;
    }
    t0 = t_near;
    t1 = t_far;
    return t0 <= t1;
}

} // namespace hf::render
