// Strokes on the flat faces of the cube (docs/rendering.md, "Strokes"): every mega-pixel whose
// centre ray lands well inside a visible face gets the number of strokes that Table 1 gives
// for the light at that point, and the strokes of a face run one way: along s = v x grad f
// where the face is turned from the viewer, along the face's own hatch tangent where it faces
// the viewer (--stroke-direction form), where the paper's rule has no direction at all.

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "host/render/camera.hpp"
#include "host/render/lighting.hpp"
#include "host/render/renderer.hpp"
#include "host/render/stroke_rules.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/cube_geometry.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

/// Where the ray of image point `point` meets the plane of `face`, and whether that is inside
/// the face by at least `margin` model units from every edge.
bool hits_face_inside(const Camera& camera, glm::dvec2 point, const CubeFace& face, double margin,
                      glm::dvec3& hit) {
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
double direction_angle(glm::dvec2 a, glm::dvec2 b) {
    const double c = std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
    return std::acos(std::min(1.0, c)) * 180.0 / 3.14159265358979;
}

struct FaceTally {
    int blocks = 0;       ///< blocks whose centre ray lands inside the face
    int table1 = 0;       ///< of them, with Table 1's count of strokes
    int strokes = 0;      ///< strokes of those blocks
    double max_turn = 0;  ///< largest angle between a stroke and the face's first stroke
    glm::dvec2 direction{0.0};
};

/// Renders the cube on the GPU (strokes, 600x600, `options` from the caller) and tallies the
/// strokes of each visible face's inner blocks.
std::map<int, FaceTally> tally_faces(const CompileResult& model, const RenderOptions& options) {
    std::string error;
    const std::optional<RenderResult> result =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    EXPECT_TRUE(result) << error;
    if (!result) {
        return {};
    }
    const Camera camera(options);
    const Lights lights = make_lights(camera, options);
    const std::vector<CubeFace> faces = cube_faces(cube_corners(model));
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
                }
            }
        }
    }
    return tallies;
}

TEST(CubeHatching, faces_get_table1_strokes_in_one_direction_each) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("cube", error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = options_for(*model, Style::Strokes, 600);
    options.stroke_direction = StrokeDirection::Form;
    options.stroke_anchor = StrokeAnchor::Surface;
    const std::map<int, FaceTally> tallies = tally_faces(*model, options);
    ASSERT_EQ(tallies.size(), 3u) << "three faces of the cube face the -z view";
    std::vector<glm::dvec2> directions;
    for (const auto& [face, tally] : tallies) {
        std::printf("cube face %d: %d blocks, %d with Table 1's count, %d strokes, directions "
                    "within %.2f degrees\n",
                    face, tally.blocks, tally.table1, tally.strokes, tally.max_turn);
        EXPECT_GT(tally.blocks, 300);
        EXPECT_EQ(tally.table1, tally.blocks) << "face " << face;
        EXPECT_GT(tally.strokes, 0) << "face " << face;
        EXPECT_LT(tally.max_turn, 1.0) << "face " << face;
        directions.push_back(tally.direction);
    }
    // Three faces, three directions.
    for (std::size_t a = 0; a < directions.size(); ++a) {
        for (std::size_t b = a + 1; b < directions.size(); ++b) {
            EXPECT_GT(direction_angle(directions[a], directions[b]), 20.0);
        }
    }
}

TEST(CubeHatching, a_face_towards_the_viewer_follows_its_hatch_tangent) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("cube", error);
    ASSERT_TRUE(model) << error;
    const std::vector<CubeFace> faces = cube_faces(cube_corners(*model));
    // Look straight at the face whose normal points most towards +z (the view's back at 0,0).
    const CubeFace* front = &faces[0];
    for (const CubeFace& face : faces) {
        if (face.normal.z > front->normal.z) {
            front = &face;
        }
    }
    RenderOptions options = options_for(*model, Style::Strokes, 600);
    options.azimuth = std::atan2(front->normal.x, front->normal.z) * 180.0 / 3.14159265358979;
    options.elevation = std::asin(front->normal.y) * 180.0 / 3.14159265358979;
    options.stroke_direction = StrokeDirection::Form;
    const Camera camera(options);
    const glm::dvec3 h = hatch_tangent(front->normal);
    const glm::dvec2 expected(glm::dot(h, camera.right_), -glm::dot(h, camera.up_));
    const std::map<int, FaceTally> form = tally_faces(*model, options);
    options.stroke_direction = StrokeDirection::Paper;
    const std::map<int, FaceTally> paper = tally_faces(*model, options);
    ASSERT_FALSE(form.empty());
    ASSERT_FALSE(paper.empty());
    // The face towards the viewer is the one with the most inner blocks.
    auto facing = [](const std::map<int, FaceTally>& tallies) {
        const FaceTally* best = &tallies.begin()->second;
        for (const auto& [face, tally] : tallies) {
            best = tally.blocks > best->blocks ? &tally : best;
        }
        return *best;
    };
    const FaceTally form_face = facing(form);
    const FaceTally paper_face = facing(paper);
    std::printf("facing cube face: form strokes %.2f degrees from its hatch tangent, paper "
                "strokes %.2f degrees from (1, 0)\n",
                direction_angle(form_face.direction, expected),
                direction_angle(paper_face.direction, glm::dvec2(1.0, 0.0)));
    EXPECT_GT(form_face.strokes, 0);
    EXPECT_EQ(form_face.table1, form_face.blocks);
    EXPECT_LT(form_face.max_turn, 1.0);
    EXPECT_LT(direction_angle(form_face.direction, expected), 1.0);
}

} // namespace
} // namespace hf::render::test
