// Lines of --lines contour (docs/rendering.md, "Lines") on the GPU renderer (EGL), against
// geometry: the silhouette's width measured along the normals of the outline on the sphere, the
// torus and the chair at 600x600 stays within 1 pixel of --line-width (the same measure of the
// paper's |cos| < T band is printed beside it for the README), and every visible edge of the
// cube is inked. GPU and CPU agree on contour pictures in gpu_vs_cpu_test.cpp.

#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "host/render/camera.hpp"
#include "host/render/renderer.hpp"
#include "tests/render/line_measure.hpp"
#include "tests/render/render_test_util.hpp"
#include "tests/render_gpu/cube_geometry.hpp"
#include "tests/render_gpu/gpu_test_util.hpp"

namespace hf::render::test {
namespace {

struct WidthCase {
    const char* model;
    double paper_threshold; ///< the paper's threshold for the model (docs/paper-notes.md)
    double line_width;
    /// Skip the points where inner lines meet the outline (measure_silhouette_width), and
    /// allow 1 point in 1000 off by more than a pixel (a jog of the outline that the corner
    /// test does not see, such as where the chair's post meets its cap).
    bool skip_junctions = false;
};

void PrintTo(const WidthCase& c, std::ostream* out) { *out << c.model << " w " << c.line_width; }

RenderResult render_gpu(const CompileResult& model, const RenderOptions& options) {
    std::string error;
    std::optional<RenderResult> result =
        render_model(model, options, Backend::Gpu, GlApi::Egl, error);
    if (!result) {
        ADD_FAILURE() << error;
        return RenderResult{};
    }
    return *result;
}

class SilhouetteWidth : public testing::TestWithParam<WidthCase> {};

TEST_P(SilhouetteWidth, stays_within_one_pixel_of_line_width) {
    const WidthCase& c = GetParam();
    std::string error;
    const std::optional<CompileResult> model = compile_project_model(c.model, error);
    ASSERT_TRUE(model) << error;
    RenderOptions options = options_for(*model, Style::Silhouette, 600);
    options.lines = Lines::Contour;
    options.line_width = c.line_width;
    const RenderResult contour = render_gpu(*model, options);
    const WidthMeasure measure =
        measure_silhouette_width(contour.image, contour.outlines, c.line_width, c.skip_junctions);

    options.lines = Lines::Paper;
    options.threshold = c.paper_threshold;
    const RenderResult paper = render_gpu(*model, options);
    const WidthMeasure paper_measure = measure_silhouette_width(paper.image, paper.outlines);
    std::printf("silhouette width %s 600x600: contour --line-width %g: min %.2f mean %.2f max "
                "%.2f (%d points, %d corners and %d junctions skipped); paper --threshold %g: min %.2f mean "
                "%.2f max %.2f\n",
                c.model, c.line_width, measure.min, measure.mean, measure.max, measure.samples,
                measure.skipped, measure.junctions, c.paper_threshold, paper_measure.min, paper_measure.mean,
                paper_measure.max);

    ASSERT_GT(measure.samples, 500);
    // Junctions are where lines meet, not most of the outline.
    EXPECT_LT(measure.junctions, (measure.samples + measure.junctions) * 3 / 10);
    std::string outliers;
    for (std::size_t k = 0; k < measure.outliers.size() && k < 20; ++k) {
        outliers += " (" + std::to_string(measure.outliers[k].first.x) + ", " +
                    std::to_string(measure.outliers[k].first.y) +
                    "): " + std::to_string(measure.outliers[k].second);
    }
    const std::size_t allowed =
        c.skip_junctions ? static_cast<std::size_t>(measure.samples) / 1000 : 0;
    EXPECT_LE(measure.outliers.size(), allowed)
        << measure.outliers.size() << " points off by more than 1 pixel:" << outliers;
}

std::string width_case_name(const testing::TestParamInfo<WidthCase>& param) {
    return std::string(param.param.model) + "_w" +
           std::to_string(static_cast<int>(param.param.line_width));
}

INSTANTIATE_TEST_SUITE_P(Models, SilhouetteWidth,
                         testing::Values(WidthCase{"sphere", 0.2, 2}, WidthCase{"torus", 0.2, 2},
                                         WidthCase{"chair", 0.3, 2, true}, WidthCase{"sphere", 0.2, 5}),
                         width_case_name);

/// Image point of world point q under the orthographic camera.
glm::dvec2 project(const Camera& camera, const glm::dvec3& q) {
    const glm::dvec3 d = q - camera.centre_;
    return glm::dvec2((glm::dot(d, camera.right_) - camera.left_) / camera.pixel_size_,
                      (camera.top_ - glm::dot(d, camera.up_)) / camera.pixel_size_);
}

/// Fraction of points along the visible edges of the cube (from 5% to 95% of each edge) that
/// have an ink pixel within 1 pixel; `inner` selects the edges between two visible faces
/// (creases), else the outline edges (between a visible and a hidden face).
double inked_edge_fraction(const GreyImage& image, const Camera& camera,
                           const std::vector<glm::dvec3>& corners, bool inner) {
    const glm::dvec3 centre(0.0);
    int samples = 0;
    int inked = 0;
    for (int a = 0; a < 8; ++a) {
        for (int axis = 0; axis < 3; ++axis) {
            const int b = a | (1 << axis);
            if (b == a) {
                continue;
            }
            // The two faces at edge ab: those containing both corners, other than along axis.
            int visible = 0;
            for (int other = 0; other < 3; ++other) {
                if (other == axis) {
                    continue;
                }
                const glm::dvec3 face_centre =
                    (corners[a] + corners[b] + corners[a ^ (1 << other)] +
                     corners[b ^ (1 << other)]) *
                    0.25;
                const glm::dvec3 normal = glm::normalize(face_centre - centre);
                visible += glm::dot(normal, camera.forward_) < 0 ? 1 : 0;
            }
            if (visible == 0 || (visible == 2) != inner) {
                continue;
            }
            const glm::dvec2 pa = project(camera, corners[a]);
            const glm::dvec2 pb = project(camera, corners[b]);
            for (double u = 0.05; u <= 0.95; u += 0.005) {
                const glm::dvec2 q = pa + (pb - pa) * u;
                bool ink = false;
                for (int dy = -1; dy <= 1 && !ink; ++dy) {
                    for (int dx = -1; dx <= 1 && !ink; ++dx) {
                        ink = image.at(static_cast<int>(q.x) + dx, static_cast<int>(q.y) + dy) <
                              k_ink_grey;
                    }
                }
                ++samples;
                inked += ink ? 1 : 0;
            }
        }
    }
    return samples > 0 ? static_cast<double>(inked) / samples : 0.0;
}

TEST(CubeEdges, contour_lines_ink_every_visible_edge) {
    std::string error;
    const std::optional<CompileResult> model = compile_project_model("cube", error);
    ASSERT_TRUE(model) << error;
    const std::vector<glm::dvec3> corners = cube_corners(*model);
    ASSERT_EQ(corners.size(), 8u);
    RenderOptions options = options_for(*model, Style::Silhouette, 600);
    options.lines = Lines::Contour;
    const RenderResult contour = render_gpu(*model, options);
    const Camera camera(options);
    const double outline = inked_edge_fraction(contour.image, camera, corners, false);
    const double inner = inked_edge_fraction(contour.image, camera, corners, true);

    options.lines = Lines::Paper;
    const RenderResult paper = render_gpu(*model, options);
    const double paper_inner = inked_edge_fraction(paper.image, camera, corners, true);
    std::printf("cube 600x600 edges inked: contour outline %.4f, inner %.4f; paper inner %.4f\n",
                outline, inner, paper_inner);
    EXPECT_EQ(outline, 1.0);
    EXPECT_EQ(inner, 1.0);
    // The paper's test finds no crease: that is what contour lines fix.
    EXPECT_LT(paper_inner, 0.05);
}

} // namespace
} // namespace hf::render::test
