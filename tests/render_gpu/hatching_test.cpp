// Strokes on the flat faces of the cube (docs/rendering.md, "Strokes"): every mega-pixel whose
// centre ray lands well inside a visible face gets the number of strokes that Table 1 gives
// for the light at that point, and the strokes of a face run one way: along s = v x grad f
// where the face is turned from the viewer, along the hatch angle where it faces the viewer
// (--stroke-direction form), where the paper's rule has no direction at all.

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host/render/camera.hpp"
#include "host/render/stroke_rules.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/cube_geometry.hpp"
#include "tests/render_gpu/face_strokes.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

/// The faces of models/cube.hf.
std::vector<CubeFace> cube_model_faces(const CompileResult& model) {
    return cube_faces(cube_corners(model));
}

TEST(CubeHatching, faces_get_table1_strokes_in_one_direction_each) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("cube", error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = options_for(*model, Style::Strokes, 600);
    options.stroke_direction = StrokeDirection::Form;
    options.stroke_anchor = StrokeAnchor::Surface;
    const std::map<int, FaceTally> tallies =
        tally_faces(*model, options, cube_model_faces(*model));
    ASSERT_EQ(tallies.size(), 3u) << "three faces of the cube face the -z view";
    std::vector<glm::dvec2> directions;
    for (const auto& [face, tally] : tallies) {
        std::printf("cube face %d: %d blocks, %d with Table 1's count, %d strokes, directions "
                    "within %.2f degrees, %.2f degrees from the rule's\n",
                    face, tally.blocks, tally.table1, tally.strokes, tally.max_turn,
                    tally.max_off);
        EXPECT_GT(tally.blocks, 300);
        EXPECT_EQ(tally.table1, tally.blocks) << "face " << face;
        EXPECT_GT(tally.strokes, 0) << "face " << face;
        EXPECT_LT(tally.max_turn, 1.0) << "face " << face;
        EXPECT_LT(tally.max_off, 1.0) << "face " << face;
        directions.push_back(tally.direction);
    }
    // Three faces, three directions.
    for (std::size_t a = 0; a < directions.size(); ++a) {
        for (std::size_t b = a + 1; b < directions.size(); ++b) {
            EXPECT_GT(direction_angle(directions[a], directions[b]), 20.0);
        }
    }
}

// Looking straight at the face whose normal points most towards +z (the view's back at 0,0):
// form strokes run along the hatch angle, paper strokes along (1, 0).
class FacingCubeFace : public testing::TestWithParam<double> {};

TEST_P(FacingCubeFace, form_strokes_follow_the_hatch_angle) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("cube", error);
    ASSERT_TRUE(model) << error;
    const std::vector<CubeFace> faces = cube_model_faces(*model);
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
    options.hatch_angle = GetParam();
    const std::map<int, FaceTally> form = tally_faces(*model, options, faces);
    options.stroke_direction = StrokeDirection::Paper;
    const std::map<int, FaceTally> paper = tally_faces(*model, options, faces);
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
    const glm::dvec2 hatch = hatch_screen_direction(GetParam());
    std::printf("facing cube face, hatch angle %.0f: form strokes %.2f degrees from it, paper "
                "strokes %.2f degrees from (1, 0)\n",
                GetParam(), direction_angle(form_face.direction, hatch),
                direction_angle(paper_face.direction, glm::dvec2(1.0, 0.0)));
    EXPECT_GT(form_face.strokes, 0);
    EXPECT_EQ(form_face.table1, form_face.blocks);
    EXPECT_LT(form_face.max_turn, 1.0);
    EXPECT_LT(form_face.max_off, 1.0);
    EXPECT_LT(direction_angle(form_face.direction, hatch), 1.0);
    EXPECT_LT(direction_angle(paper_face.direction, glm::dvec2(1.0, 0.0)), 1.0);
}

INSTANTIATE_TEST_SUITE_P(HatchAngles, FacingCubeFace, testing::Values(45.0, 120.0));

} // namespace
} // namespace hf::render::test
