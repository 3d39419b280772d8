#pragma once
// Strokes of flat faces, block by block: which mega-pixels' centre rays land well inside a face,
// how many strokes each got against Table 1, and how far their directions stray from one
// another and from the direction the rules give the face (docs/rendering.md, "Strokes").

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "host/render/camera.hpp"
#include "host/render/lighting.hpp"
#include "host/render/renderer.hpp"
#include "host/render/stroke_rules.hpp"
#include "tests/render_gpu/cube_geometry.hpp"

namespace hf::render::test {

/// Where the ray of image point `point` meets the plane of `face`, and whether that is inside
/// the face by at least `margin` model units from every edge.
inline bool hits_face_inside(const Camera& camera, glm::dvec2 point, const CubeFace& face,
                             double margin, glm::dvec3& hit) {
    const Ray ray = camera.ray_at(point.x, point.y);
    const double denom = glm::dot(ray.direction, face.normal);
    if (denom >= 0) {
        return false; // the face is turned away
    }
    const double t = glm::dot(face.corners[0] - ray.origin, face.normal) / denom;
    hit = ray.origin + ray.direction * t;
    for (int k = 0; k < 4; ++k) {
        const glm::dvec3 a = face.corners[static_cast<std::size_t>(k)];
        const glm::dvec3 b = face.corners[static_cast<std::size_t>((k + 1) % 4)];
        glm::dvec3 inward = glm::normalize(glm::cross(face.normal, b - a));
        if (glm::dot(inward, face.corners[static_cast<std::size_t>((k + 2) % 4)] - a) < 0) {
            inward = -inward; // the corners run the other way round this face
        }
        if (glm::dot(hit - a, inward) < margin) {
            return false;
        }
    }
    return true;
}

/// Angle between two undirected screen directions, degrees (0..90).
inline double direction_angle(glm::dvec2 a, glm::dvec2 b) {
    const double c = std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
    return std::acos(std::min(1.0, c)) * 180.0 / 3.14159265358979;
}

/// The strokes of one face's inner blocks.
struct FaceTally {
    int blocks = 0;        ///< blocks whose centre ray lands inside the face
    int table1 = 0;        ///< of them, with Table 1's count of strokes
    int strokes = 0;       ///< strokes of those blocks
    double max_turn = 0;   ///< largest angle between a stroke and the face's first stroke
    double max_off = 0;    ///< largest angle between a stroke and the face's rule direction
    glm::dvec2 direction{0.0}; ///< the face's first stroke
};

/// The direction the options' rule gives a block of `face` whose centre ray is `ray`.
inline glm::dvec2 rule_direction(const RenderOptions& options, const Camera& camera,
                                 const Ray& ray, const CubeFace& face) {
    return options.stroke_direction == StrokeDirection::Form
               ? form_direction(ray.direction, face.normal, camera.right_, camera.up_,
                                hatch_screen_direction(options.hatch_angle))
               : stroke_direction(ray.direction, face.normal, camera.right_, camera.up_);
}

/// Renders `model` on the GPU (EGL) with `options` (style strokes) and tallies the strokes of
/// the blocks whose centre rays land at least 8 pixels inside each of `faces`, by face index.
inline std::map<int, FaceTally> tally_faces(const CompileResult& model,
                                            const RenderOptions& options,
                                            const std::vector<CubeFace>& faces) {
    std::string error;
    const std::optional<RenderResult> result =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    EXPECT_TRUE(result) << error;
    if (!result) {
        return {};
    }
    const Camera camera(options);
    const Lights lights = make_lights(camera, options);
    std::map<std::pair<int, int>, std::vector<StrokeSegment>> by_block;
    for (const StrokeSegment& s : result->strokes) {
        by_block[{s.block_x, s.block_y}].push_back(s);
    }
    std::map<int, FaceTally> tallies;
    const int blocks_x = (options.width + 7) / 8;
    const int blocks_y = (options.height + 7) / 8;
    for (int by = 0; by < blocks_y; ++by) {
        for (int bx = 0; bx < blocks_x; ++bx) {
            const glm::dvec2 centre(8.0 * bx + 4.0, 8.0 * by + 4.0);
            for (std::size_t f = 0; f < faces.size(); ++f) {
                glm::dvec3 hit;
                // 8 pixels from the edges: well away from the lines and from rounding.
                if (!hits_face_inside(camera, centre, faces[f], 8 * camera.pixel_size_, hit)) {
                    continue;
                }
                const double e = light_intensity(faces[f].normal, hit, lights);
                const int expected = strokes_for_black_count(black_count(64.0 * e));
                const glm::dvec2 rule =
                    rule_direction(options, camera, camera.ray_at(centre.x, centre.y), faces[f]);
                const std::vector<StrokeSegment>& strokes = by_block[{bx, by}];
                FaceTally& tally = tallies[static_cast<int>(f)];
                ++tally.blocks;
                tally.table1 += static_cast<int>(strokes.size()) == expected ? 1 : 0;
                for (const StrokeSegment& s : strokes) {
                    ++tally.strokes;
                    if (tally.direction == glm::dvec2(0.0)) {
                        tally.direction = s.to - s.from;
                    }
                    tally.max_turn =
                        std::max(tally.max_turn, direction_angle(s.to - s.from, tally.direction));
                    tally.max_off = std::max(tally.max_off, direction_angle(s.to - s.from, rule));
                }
            }
        }
    }
    return tallies;
}

} // namespace hf::render::test
