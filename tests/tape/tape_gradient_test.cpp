// The gradient evaluator against central differences of the point evaluator on models of every
// kind, at hashed points of their boxes away from kinks (where two step sizes agree).

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/tape/gradient_evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "tests/tape/tape_compare.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

constexpr int k_points = 100;

// Not sardef.hf: its hfDInt and hfDUni corners (both fields positive or both negative, within
// the blend) are found by bisection, whose derivative is the bracket's, not the root's
// (docs/tape.md).
const char* const k_models[] = {"sphere.hf",      "torus.hf",    "blobs.hf",    "chair.hf",
                                "twisted_bar.hf", "ant.hf",      "distance.hf", "convolution.hf",
                                "convmesh.hf",    "spacemap.hf", "bezier.hf",   "noise_rock.hf",
                                "corpus/lamp.hf"};

// Central difference of the field along `axis` with step h.
double central(tape::PointEvaluator& points, glm::dvec3 p, int axis, double h) {
    glm::dvec3 forward = p;
    glm::dvec3 back = p;
    forward[axis] += h;
    back[axis] -= h;
    return (points.value(forward) - points.value(back)) / (2.0 * h);
}

class TapeGradient : public ::testing::TestWithParam<const char*> {};

TEST_P(TapeGradient, MatchesCentralDifferences) {
    const fs::path file = fs::path(HFSKETCH_MODELS_DIR) / GetParam();
    std::string error;
    const auto source = read_source_file(file.string(), error);
    ASSERT_TRUE(source) << error;
    CompileOptions options;
    options.emit_glsl = false;
    const CompileResult result = compile(*source, options);
    ASSERT_TRUE(result.ok);
    const std::vector<double> params = result.info.params.value_or(std::vector<double>{});
    const tape::LowerResult lowered = tape::lower(*result.program, params);
    ASSERT_TRUE(lowered.tape) << lowered.reason;
    tape::PointEvaluator points(*lowered.tape);
    tape::GradientEvaluator gradients(*lowered.tape);
    const Bbox box = result.info.bbox.value_or(Bbox{});
    const double h = 1e-5 * std::hypot(box.max[0] - box.min[0], box.max[1] - box.min[1],
                                       box.max[2] - box.min[2]);
    std::uint64_t state = 0x9e3779b97f4a7c15ull;
    int finite = 0;
    int checked = 0;
    for (int i = 0; i < k_points; ++i) {
        glm::dvec3 p;
        for (int axis = 0; axis < 3; ++axis) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
            p[axis] = box.min[axis] + u * (box.max[axis] - box.min[axis]);
        }
        const tape::ValueGradient vg = gradients.evaluate(p);
        const double value = points.value(p);
        ASSERT_TRUE(test::bit_equal(vg.value, value))
            << GetParam() << " at " << p.x << " " << p.y << " " << p.z;
        if (!std::isfinite(value)) {
            continue;
        }
        ++finite;
        bool smooth = true;
        glm::dvec3 difference(0.0);
        for (int axis = 0; axis < 3; ++axis) {
            const double coarse = central(points, p, axis, h);
            difference[axis] = central(points, p, axis, 0.5 * h);
            smooth = smooth && std::isfinite(coarse) && std::isfinite(difference[axis]) &&
                     std::abs(coarse - difference[axis]) <= 1e-6 * (1.0 + std::abs(coarse));
        }
        if (!smooth) {
            continue;
        }
        ++checked;
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_NEAR(vg.gradient[axis], difference[axis],
                        1e-5 * (1.0 + std::abs(difference[axis])))
                << GetParam() << " axis " << axis << " at " << p.x << " " << p.y << " " << p.z;
        }
    }
    EXPECT_GE(2 * checked, finite) << GetParam() << ": most points near a kink";
}

INSTANTIATE_TEST_SUITE_P(Models, TapeGradient, ::testing::ValuesIn(k_models),
                         [](const auto& test_info) {
                             std::string name = test_info.param;
                             name = name.substr(0, name.find('.'));
                             for (char& c : name) {
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             }
                             return name;
                         });

} // namespace
} // namespace hf
