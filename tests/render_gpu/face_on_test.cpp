// Strokes on faces that look straight, or nearly, at the viewer (--stroke-direction form, the
// default): the most basic HyperFun model, a 12-unit block (models/block.hf), seen along -z as
// the paper looks and turned by 0.1, 1 and 5 degrees, and csg.hf (a cube minus a sphere,
// written by others).
// Every block inside a face has its strokes within 1 degree of the face's one direction, the
// rule's direction for that face (docs/rendering.md, "Strokes"), and the GPU draws what the CPU
// reference draws within the regression tests' tolerance. Before the hatch angle, the face
// towards the viewer came out as a basket weave, its blocks' strokes vertical or horizontal by
// float noise in the normal, and GPU and CPU differed on 2.2% of the block's pixels.

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/face_strokes.hpp"
#include "tests/render_gpu/gpu_cpu_match.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

/// The six faces of models/block.hf.
std::vector<CubeFace> block_faces() {
    std::vector<glm::dvec3> corners;
    for (int k = 0; k < 8; ++k) {
        corners.emplace_back((k & 1) ? 6.0 : -6.0, (k & 2) ? 6.0 : -6.0, (k & 4) ? 6.0 : -6.0);
    }
    return cube_faces(corners);
}

/// The defaults of `hfsketch render` (form strokes on surface particles, contour lines) at
/// `size`, the view turned by `tilt` degrees in azimuth and half that in elevation.
RenderOptions face_on_options(const CompileResult& model, Style style, int size, double tilt) {
    RenderOptions options = options_for(model, style, size);
    options.lines = Lines::Contour;
    options.stroke_direction = StrokeDirection::Form;
    options.stroke_anchor = StrokeAnchor::Surface;
    options.azimuth = tilt;
    options.elevation = 0.5 * tilt;
    return options;
}

class TiltedBlock : public testing::TestWithParam<double> {};

TEST_P(TiltedBlock, every_face_keeps_one_direction) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("block", error);
    ASSERT_TRUE(model) << error;
    const RenderOptions options = face_on_options(*model, Style::Strokes, 600, GetParam());
    const std::map<int, FaceTally> tallies = tally_faces(*model, options, block_faces());
    ASSERT_FALSE(tallies.empty()) << "no block lands inside a face";
    int front_blocks = 0;
    for (const auto& [face, tally] : tallies) {
        std::printf("block at tilt %.1f, face %d: %d blocks, %d strokes, within %.3f degrees of "
                    "each other and %.3f of the rule's direction\n",
                    GetParam(), face, tally.blocks, tally.strokes, tally.max_turn, tally.max_off);
        EXPECT_EQ(tally.table1, tally.blocks) << "face " << face;
        EXPECT_LT(tally.max_turn, 1.0) << "face " << face;
        EXPECT_LT(tally.max_off, 1.0) << "face " << face;
        front_blocks = std::max(front_blocks, tally.blocks);
    }
    // The face towards the viewer fills most of the picture, with strokes in it.
    EXPECT_GT(front_blocks, 2500);
}

INSTANTIATE_TEST_SUITE_P(Degrees, TiltedBlock, testing::Values(0.0, 0.1, 1.0, 5.0));

TEST(TiltedBlock, the_face_towards_the_viewer_hatches_along_the_hatch_angle) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("block", error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = face_on_options(*model, Style::Strokes, 600, 0.0);
    for (const double angle : {45.0, 0.0, 100.0}) {
        options.hatch_angle = angle;
        const std::map<int, FaceTally> tallies = tally_faces(*model, options, block_faces());
        ASSERT_EQ(tallies.size(), 1u) << "at view 0,0 only the front face is seen";
        const FaceTally& front = tallies.begin()->second;
        EXPECT_GT(front.strokes, 0);
        EXPECT_LT(direction_angle(front.direction, hatch_screen_direction(angle)), 1.0)
            << "hatch angle " << angle;
    }
}

/// A face-on case of the GPU-versus-CPU comparison: a model, its size and view tilt.
struct FaceOnCase {
    const char* name;
    int size;
    double tilt;
};

void PrintTo(const FaceOnCase& c, std::ostream* out) {
    *out << c.name << " at " << c.size << "x" << c.size << ", tilt " << c.tilt;
}

/// models/block.hf, or a model of models/others/.
std::optional<CompileResult> compile_face_on_model(const FaceOnCase& c, std::string& error) {
    if (std::string(c.name) == "block") {
        return compile_project_model("block", error);
    }
    return compile_model_file(std::string(HFSKETCH_OTHERS_MODELS_DIR) + "/" + c.name + ".hf",
                              error);
}

class FaceOnMatchesCpu : public testing::TestWithParam<FaceOnCase> {};

TEST_P(FaceOnMatchesCpu, strokes) {
    const FaceOnCase& c = GetParam();
    std::string error;
    const std::optional<CompileResult> model = compile_face_on_model(c, error);
    ASSERT_TRUE(model) << error;
    expect_gpu_matches_cpu(*model, face_on_options(*model, Style::Strokes, c.size, c.tilt));
}

const FaceOnCase k_face_on_cases[] = {
    {"block", 600, 0.0}, {"block", 600, 0.1}, {"block", 600, 1.0}, {"block", 600, 5.0},
    {"csg", 600, 0.0},   {"csg", 300, 0.0},   {"csg", 160, 0.0},
};

std::string face_on_name(const testing::TestParamInfo<FaceOnCase>& info) {
    std::string name = std::string(info.param.name) + "_" + std::to_string(info.param.size) +
                       "_tilt_" + std::to_string(static_cast<int>(info.param.tilt * 10));
    return name;
}

INSTANTIATE_TEST_SUITE_P(Models, FaceOnMatchesCpu, testing::ValuesIn(k_face_on_cases),
                         face_on_name);

} // namespace
} // namespace hf::render::test
