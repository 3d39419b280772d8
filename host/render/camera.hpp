#pragma once
// The camera of docs/rendering.md ("Camera"): the view frame, the orthographic and perspective
// rays of image points, and the slab clip of a ray to the bbox.
// GLSL twin: glsl/render/camera.glsl (the host uploads the Camera fields as uniforms; ray_at
// and clip_to_box are written line for line there).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "host/render/render_options.hpp"

namespace hf::render {

/// A ray o + t v (v unit length).
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
};

/// The camera of one render, built from RenderOptions (bbox, view, perspective, zoom, pan,
/// size).
struct Camera {
    /// Builds the view frame and the projection from `options` (docs/rendering.md, "Camera").
    explicit Camera(const RenderOptions& options);

    /// The ray of image point (px, py) in pixel units (x right, y down, pixel (i, j) has its
    /// centre at (i + 0.5, j + 0.5)).
    Ray ray_at(double px, double py) const;

    /// The image point (pixel units, as ray_at takes them) that world point `q` projects to;
    /// perspective: q must lie in front of the eye.
    glm::dvec2 image_point(const glm::dvec3& q) const;

    int width_ = 0;
    int height_ = 0;
    glm::dvec3 box_min_{0.0};
    glm::dvec3 box_max_{0.0};
    /// Bbox centre c and diagonal length D.
    glm::dvec3 centre_{0.0};
    double diagonal_ = 0;

    /// View frame: back points from the centre towards the viewer, forward = -back.
    glm::dvec3 right_{1.0, 0.0, 0.0};
    glm::dvec3 up_{0.0, 1.0, 0.0};
    glm::dvec3 forward_{0.0, 0.0, -1.0};
    glm::dvec3 back_{0.0, 0.0, 1.0};

    bool perspective_ = false;
    /// Orthographic: image-plane offsets of the left and top edges along right / up, the pixel
    /// size s and the start offset b along back (all in model units).
    double left_ = 0;
    double top_ = 0;
    double pixel_size_ = 0;
    double start_back_ = 0;
    /// Perspective: eye position and tan(FOV / 2).
    glm::dvec3 eye_{0.0};
    double tan_half_fov_ = 0;
};

/// Clips `ray` to the box [box_min, box_max] (slab test). On success returns true with the
/// parameter interval [t0, t1] (t0 >= 0) and `entry_normal`, the outward normal of the box face
/// the ray enters through (-direction when the origin is already inside). Returns false when the
/// ray misses the box.
bool clip_to_box(const Ray& ray, const glm::dvec3& box_min, const glm::dvec3& box_max, double& t0,
                 double& t1, glm::dvec3& entry_normal);

} // namespace hf::render
