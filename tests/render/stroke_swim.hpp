#pragma once
// How much the stroke pattern changes between two frames of a moving camera, measured on the
// surface (the README's turntable numbers and tests/render_gpu/swim_test.cpp).

#include <cmath>

#include <glm/geometric.hpp>

#include "host/render/camera.hpp"
#include "host/render/image.hpp"
#include "host/render/render_options.hpp"

namespace hf::render::test {

/// A pixel darker than this carries stroke ink (ink is at most 0.75 * 255 grey).
inline constexpr int k_stroke_ink_grey = 250;

struct SwimMeasure {
    long long compared = 0; ///< pixels of frame b seen in both frames with ink in either
    long long changed = 0;  ///< of them, inked in one frame only
    double fraction() const {
        return compared > 0 ? static_cast<double>(changed) / static_cast<double>(compared) : 0.0;
    }
};

/// Whether `image` has ink at pixel (i, j) or one of its 8 neighbours.
inline bool ink_near(const GreyImage& image, int i, int j) {
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const int x = i + dx;
            const int y = j + dy;
            if (x >= 0 && y >= 0 && x < image.width && y < image.height &&
                image.at(x, y) < k_stroke_ink_grey) {
                return true;
            }
        }
    }
    return false;
}

/// Carries pixel (i, j) of frame b to the surface point it shows and into frame a: true with
/// q, the image point there, and (ia, ja), its pixel, when frame a's pixel shows the same point
/// (within 2 pixel sizes: not hidden in a); false for a miss in either frame or outside a.
inline bool carry_to_frame(const RenderResult& a, const Camera& camera_a, const RenderResult& b,
                           const Camera& camera_b, int i, int j, glm::dvec2& q, int& ia,
                           int& ja) {
    const std::size_t kb = static_cast<std::size_t>(j) * b.image.width + i;
    if (b.hit_t[kb] < 0) {
        return false;
    }
    const Ray ray_b = camera_b.ray_at(i + 0.5, j + 0.5);
    const glm::dvec3 p = ray_b.origin + ray_b.direction * static_cast<double>(b.hit_t[kb]);
    q = camera_a.image_point(p);
    ia = static_cast<int>(std::floor(q.x));
    ja = static_cast<int>(std::floor(q.y));
    if (ia < 0 || ja < 0 || ia >= a.image.width || ja >= a.image.height) {
        return false;
    }
    const std::size_t ka = static_cast<std::size_t>(ja) * a.image.width + ia;
    if (a.hit_t[ka] < 0) {
        return false;
    }
    const Ray ray_a = camera_a.ray_at(ia + 0.5, ja + 0.5);
    const glm::dvec3 pa = ray_a.origin + ray_a.direction * static_cast<double>(a.hit_t[ka]);
    return glm::length(pa - p) <= 2.0 * camera_a.pixel_size_;
}

/// The stroke swim from frame a to frame b (rendered with options_a / options_b, results with
/// hit_t): every pixel of b that hit is carried to the surface point it shows, and that point
/// into frame a (Camera::image_point); where frame a's pixel there shows the same point (within
/// 2 pixel sizes: not hidden in a), the two pixels are compared. Of the compared pixels with ink
/// in either frame, the measure is the fraction whose ink has no ink of the other frame within
/// a pixel (b's ink against a's 3x3 around the carried point, a's ink against b's 3x3 around
/// the pixel): about 0 when the strokes stay on the surface (rounding moves a stroke by a
/// pixel), about 1 when the pattern is unrelated.
inline SwimMeasure stroke_swim(const RenderResult& a, const RenderOptions& options_a,
                               const RenderResult& b, const RenderOptions& options_b) {
    const Camera camera_a(options_a);
    const Camera camera_b(options_b);
    SwimMeasure measure;
    for (int j = 0; j < b.image.height; ++j) {
        for (int i = 0; i < b.image.width; ++i) {
            glm::dvec2 q;
            int ia = 0;
            int ja = 0;
            if (!carry_to_frame(a, camera_a, b, camera_b, i, j, q, ia, ja)) {
                continue;
            }
            const std::size_t ka = static_cast<std::size_t>(ja) * a.image.width + ia;
            const std::size_t kb = static_cast<std::size_t>(j) * b.image.width + i;
            const bool ink_a = a.image.pixels[ka] < k_stroke_ink_grey;
            const bool ink_b = b.image.pixels[kb] < k_stroke_ink_grey;
            if (ink_a || ink_b) {
                ++measure.compared;
                const bool lost = (ink_b && !ink_near(a.image, ia, ja)) ||
                                  (ink_a && !ink_near(b.image, i, j));
                measure.changed += lost ? 1 : 0;
            }
        }
    }
    return measure;
}

/// The stroke swim from frame a to frame b by the strokes themselves: the midpoint of every
/// stroke of frame b (RenderResult::strokes) is carried to the surface point its pixel shows and
/// into frame a, as in stroke_swim; the measure is the fraction of those (seen in both frames)
/// with no stroke midpoint of frame a within 1 pixel: 0 when every stroke stays where it was on
/// the surface, near 1 when the strokes are placed anew.
inline SwimMeasure stroke_point_swim(const RenderResult& a, const RenderOptions& options_a,
                                     const RenderResult& b, const RenderOptions& options_b) {
    const Camera camera_a(options_a);
    const Camera camera_b(options_b);
    SwimMeasure measure;
    for (const StrokeSegment& s : b.strokes) {
        const glm::dvec2 m = (s.from + s.to) * 0.5;
        const int i = static_cast<int>(std::floor(m.x));
        const int j = static_cast<int>(std::floor(m.y));
        if (i < 0 || j < 0 || i >= b.image.width || j >= b.image.height) {
            continue;
        }
        glm::dvec2 q;
        int ia = 0;
        int ja = 0;
        if (!carry_to_frame(a, camera_a, b, camera_b, i, j, q, ia, ja)) {
            continue;
        }
        q += m - glm::dvec2(i + 0.5, j + 0.5);
        ++measure.compared;
        bool found = false;
        for (const StrokeSegment& t : a.strokes) {
            if (glm::length((t.from + t.to) * 0.5 - q) < 1.0) {
                found = true;
                break;
            }
        }
        measure.changed += found ? 0 : 1;
    }
    return measure;
}

} // namespace hf::render::test
