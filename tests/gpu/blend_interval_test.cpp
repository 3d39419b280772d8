// The interval forms of the SARDEF operations and stripe blends (hfDUni, hfDInt, hfDSub,
// hfDBlendUni, hfDBlendInt; hf2glsl/library/sardef_interval.cpp and glsl/library/iv_sardef.glsl)
// over boxes of the (f1, f2) plane that reach every branch of the point forms: the zero band,
// mixed signs, the angle blends (alpha below, at and above 22.5 and 45 degrees, and negative),
// the corner and stripe blends, and their edges. For each operation, r and alpha:
// - CPU: Evaluator::interval contains Evaluator::value at every sample of the box;
// - GPU: hf_model_interval contains hf_model at every sample (float boxes and points);
// - both are useful: a small box whose samples are all below -0.05 gets an interval below 0,
//   which is what lets the marching skip it (before these forms every box was unknown), unless
//   it reaches the edge |f| = 1e-7 of the SARDEF zero band, where the point forms give 0.

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "tests/gpu/probe_boxes.hpp"
#include "tests/interval/boxes.hpp"

namespace hf::test {
namespace {

constexpr std::uint64_t k_seed = 20261218;
constexpr int k_boxes = 600;
constexpr int k_interior = 12;
/// Boxes of at most this width whose samples all lie below -k_clear_margin must be proved < 0.
constexpr double k_small_box = 0.02;
constexpr double k_clear_margin = 0.05;

struct BlendCase {
    const char* call; // the HyperFun call, of x[1] and x[2]
    double r;         // the scale of the (f1, f2) region the boxes cover
};

const BlendCase k_cases[] = {
    {"hfDUni(x[1], x[2], 0.3, 0.3)", 0.3},
    {"hfDUni(x[1], x[2], 1.0, 0.0)", 1.0},
    {"hfDUni(x[1], x[2], 0.5, 0.39269908169872414)", 0.5}, // 22.5 degrees: a = 0
    {"hfDUni(x[1], x[2], 0.2, 1.0)", 0.2},
    {"hfDUni(x[1], x[2], 0.4, -0.3)", 0.4},
    {"hfDInt(x[1], x[2], 0.4, 0.3)", 0.4},
    {"hfDInt(x[1], x[2], 2.0, 0.7)", 2.0},
    {"hfDInt(x[1], x[2], 0.1, 0.39269908169872414)", 0.1},
    {"hfDSub(x[1], x[2], 0.4, 0.3)", 0.4},
    {"hfDSub(x[1], x[2], 1.5, 1.2)", 1.5},
    {"hfDBlendUni(x[1], x[2], 0.3)", 0.3},
    {"hfDBlendUni(x[1], x[2], 1.0)", 1.0},
    {"hfDBlendUni(x[1], x[2], -0.2)", 0.2},
    {"hfDBlendInt(x[1], x[2], 0.4)", 0.4},
    {"hfDBlendInt(x[1], x[2], 0.05)", 0.3},
};

std::string source_of(const BlendCase& c) {
    return std::string("blend(x[3], a[1])\n{\n  blend = ") + c.call + ";\n}\n";
}

/// Boxes of the (f1, f2) plane (z fixed at 0): centres over [-5r - 1, 5r + 1]^2, a quarter of
/// them on the diagonal, a tenth at the zero band; widths from 1e-6 to 1.
std::vector<Box> plane_boxes(double r) {
    HashStream hash(k_seed);
    const double reach = 5.0 * r + 1.0;
    const double widths[] = {1e-6, 1e-3, 0.01, k_small_box, 0.2, 1.0};
    std::vector<Box> boxes;
    for (int b = 0; b < k_boxes; ++b) {
        double x = reach * (2.0 * hash.next() - 1.0);
        double y = reach * (2.0 * hash.next() - 1.0);
        if (b % 4 == 1) {
            y = x + 0.1 * r * (2.0 * hash.next() - 1.0);
        }
        if (b % 10 == 3) {
            x = 1e-7 * (2.0 * hash.next() - 1.0);
        }
        const double w = widths[b % 6];
        const double h = widths[(b / 6) % 6];
        boxes.push_back(
            {glm::dvec3(x - 0.5 * w, y - 0.5 * h, 0.0), glm::dvec3(x + 0.5 * w, y + 0.5 * h, 0.0)});
    }
    return boxes;
}

/// Whether the box reaches the SARDEF zero band's edge |f1| = 1e-7 or |f2| = 1e-7 (where the
/// point forms fall through to 0).
bool reaches_zero_band(const glm::dvec3& lo, const glm::dvec3& hi) {
    const double edge = 1e-6;
    return (lo.x <= edge && hi.x >= -edge) || (lo.y <= edge && hi.y >= -edge);
}

std::vector<glm::dvec3> samples_of(const Box& box, HashStream& hash) {
    std::vector<glm::dvec3> points = box_samples(box, k_interior, hash);
    // Points on the diagonal f1 = f2 (where the blends are in their middle) when it crosses.
    for (double s : {0.25, 0.5, 0.75}) {
        const double lo = std::max(box.lo.x, box.lo.y);
        const double hi = std::min(box.hi.x, box.hi.y);
        if (lo <= hi) {
            const double v = lo + s * (hi - lo);
            points.emplace_back(v, v, 0.0);
        }
    }
    return points;
}

CompileResult compile_blend(const BlendCase& c) {
    CompileOptions options;
    options.validate_glsl = false;
    return compile(SourceFile{"blend.hf", source_of(c)}, options);
}

class BlendInterval : public testing::TestWithParam<BlendCase> {};

TEST_P(BlendInterval, cpu_interval_contains_cpu_values) {
    const BlendCase& c = GetParam();
    const CompileResult compiled = compile_blend(c);
    ASSERT_TRUE(compiled.ok) << source_of(c);
    Evaluator evaluator(compiled.program, {});
    HashStream hash(k_seed + 1);
    int violations = 0;
    int unknown = 0;
    int unproved = 0;
    std::ostringstream report;
    for (const Box& box : plane_boxes(c.r)) {
        const Interval bounds = evaluator.interval(box.lo, box.hi);
        if (std::isinf(bounds.lo) && std::isinf(bounds.hi) && ++unknown <= 5) {
            report << "[" << box.lo.x << ", " << box.hi.x << "] x [" << box.lo.y << ", " << box.hi.y
                   << "]: unknown\n";
        }
        double highest = -INFINITY;
        for (const glm::dvec3& p : samples_of(box, hash)) {
            const double v = evaluator.value(p);
            highest = std::max(highest, v);
            if (!(bounds.lo <= v && v <= bounds.hi) && ++violations <= 5) {
                report << "[" << box.lo.x << ", " << box.hi.x << "] x [" << box.lo.y << ", "
                       << box.hi.y << "]: [" << bounds.lo << ", " << bounds.hi << "] misses " << v
                       << " at (" << p.x << ", " << p.y << ")\n";
            }
        }
        const bool small = box.hi.x - box.lo.x <= k_small_box &&
                           box.hi.y - box.lo.y <= k_small_box && !reaches_zero_band(box.lo, box.hi);
        if (small && highest < -k_clear_margin && !(bounds.hi < 0.0) && ++unproved <= 5) {
            report << "[" << box.lo.x << ", " << box.hi.x << "] x [" << box.lo.y << ", " << box.hi.y
                   << "]: every sample <= " << highest << " but the interval is [" << bounds.lo
                   << ", " << bounds.hi << "]\n";
        }
    }
    std::printf("%s: %d boxes, %d unknown, %d violations, %d clear boxes not proved\n", c.call,
                k_boxes, unknown, violations, unproved);
    EXPECT_EQ(violations, 0) << report.str();
    EXPECT_EQ(unknown, 0) << report.str();
    EXPECT_EQ(unproved, 0) << report.str();
}

TEST_P(BlendInterval, gpu_interval_contains_gpu_values) {
    const BlendCase& c = GetParam();
    const CompileResult compiled = compile_blend(c);
    ASSERT_TRUE(compiled.ok) << source_of(c);
    ProbeBoxes boxes;
    HashStream hash(k_seed + 2);
    for (const Box& box : plane_boxes(c.r)) {
        boxes.add(box, samples_of(box, hash));
    }
    boxes.first_point.push_back(boxes.points.size());
    std::string error;
    const std::optional<ProbeValues> probed = run_probes(compiled.glsl, boxes, error);
    ASSERT_TRUE(probed) << error;

    int violations = 0;
    int unknown = 0;
    int unproved = 0;
    std::ostringstream report;
    for (std::size_t b = 0; b < boxes.lo.size(); ++b) {
        const glm::vec2 bounds = probed->intervals[b];
        if (std::isinf(bounds.x) && std::isinf(bounds.y) && ++unknown <= 5) {
            report << "[" << boxes.lo[b].x << ", " << boxes.hi[b].x << "] x [" << boxes.lo[b].y
                   << ", " << boxes.hi[b].y << "]: unknown\n";
        }
        float highest = -INFINITY;
        for (std::size_t i = boxes.first_point[b]; i < boxes.first_point[b + 1]; ++i) {
            const float v = probed->values[i];
            highest = std::max(highest, v);
            if (!(bounds.x <= v && v <= bounds.y) && ++violations <= 5) {
                report << "[" << boxes.lo[b].x << ", " << boxes.hi[b].x << "] x [" << boxes.lo[b].y
                       << ", " << boxes.hi[b].y << "]: [" << bounds.x << ", " << bounds.y
                       << "] misses " << v << " at (" << boxes.points[i].x << ", "
                       << boxes.points[i].y << ")\n";
            }
        }
        const bool small = boxes.hi[b].x - boxes.lo[b].x <= k_small_box &&
                           boxes.hi[b].y - boxes.lo[b].y <= k_small_box &&
                           !reaches_zero_band(boxes.lo[b], boxes.hi[b]);
        if (small && highest < -k_clear_margin && !(bounds.y < 0.0f) && ++unproved <= 5) {
            report << "[" << boxes.lo[b].x << ", " << boxes.hi[b].x << "] x [" << boxes.lo[b].y
                   << ", " << boxes.hi[b].y << "]: every sample <= " << highest
                   << " but the interval is [" << bounds.x << ", " << bounds.y << "]\n";
        }
    }
    std::printf("%s: %d boxes, %d unknown, %d violations, %d clear boxes not proved\n", c.call,
                k_boxes, unknown, violations, unproved);
    EXPECT_EQ(violations, 0) << report.str();
    EXPECT_EQ(unknown, 0) << report.str();
    EXPECT_EQ(unproved, 0) << report.str();
}

std::string case_name(const testing::TestParamInfo<BlendCase>& info) {
    std::string name = std::to_string(info.index) + "_";
    for (const char* p = info.param.call; *p != '(' && *p != '\0'; ++p) {
        name += *p;
    }
    return name;
}

INSTANTIATE_TEST_SUITE_P(Sardef, BlendInterval, testing::ValuesIn(k_cases), case_name);

// The union blends of two operands both well below 0 are below 0, also over boxes too wide for
// the check above, where the operands' difference leaves the stripe |f1 - f2| <= r somewhere:
// the stripe branch is bounded over the stripe's part of the box only. (Before, such boxes got 0
// as their upper bound, from the point form's "no root" case, which no point of the stripe
// reaches, and models of blended distance primitives were marched point by point.)
class FarNegativeUnion : public testing::TestWithParam<BlendCase> {};

std::vector<Box> far_negative_boxes() {
    HashStream hash(k_seed + 3);
    std::vector<Box> boxes = {{glm::dvec3(-3.27, -3.47, 0.0), glm::dvec3(-3.15, -3.30, 0.0)}};
    while (boxes.size() < 200) {
        const glm::dvec3 lo(-4.0 + 3.0 * hash.next(), -4.0 + 3.0 * hash.next(), 0.0);
        const glm::dvec3 size(0.5 * hash.next(), 0.5 * hash.next(), 0.0);
        boxes.push_back({lo, glm::min(lo + size, glm::dvec3(-0.5, -0.5, 0.0))});
    }
    return boxes;
}

TEST_P(FarNegativeUnion, is_proved_below_zero_on_cpu_and_gpu) {
    const BlendCase& c = GetParam();
    const CompileResult compiled = compile_blend(c);
    ASSERT_TRUE(compiled.ok) << source_of(c);
    Evaluator evaluator(compiled.program, {});
    ProbeBoxes probe_boxes;
    int cpu_unproved = 0;
    for (const Box& box : far_negative_boxes()) {
        probe_boxes.add(box, {box.lo});
        const Interval bounds = evaluator.interval(box.lo, box.hi);
        EXPECT_TRUE(bounds.hi < 0.0 || ++cpu_unproved > 5)
            << c.call << " over [" << box.lo.x << ", " << box.hi.x << "] x [" << box.lo.y << ", "
            << box.hi.y << "]: [" << bounds.lo << ", " << bounds.hi << "]";
    }
    probe_boxes.first_point.push_back(probe_boxes.points.size());
    std::string error;
    const std::optional<ProbeValues> probed = run_probes(compiled.glsl, probe_boxes, error);
    ASSERT_TRUE(probed) << error;
    int gpu_unproved = 0;
    for (std::size_t b = 0; b < probe_boxes.lo.size(); ++b) {
        EXPECT_TRUE(probed->intervals[b].y < 0.0f || ++gpu_unproved > 5)
            << c.call << " on the GPU over [" << probe_boxes.lo[b].x << ", " << probe_boxes.hi[b].x
            << "] x [" << probe_boxes.lo[b].y << ", " << probe_boxes.hi[b].y << "]: ["
            << probed->intervals[b].x << ", " << probed->intervals[b].y << "]";
    }
}

const BlendCase k_union_cases[] = {
    {"hfDBlendUni(x[1], x[2], 0.05)", 0.05},
    {"hfDBlendUni(x[1], x[2], 0.3)", 0.3},
    {"hfDUni(x[1], x[2], 0.05, 0.5)", 0.05},
    {"hfDUni(x[1], x[2], 0.3, 0.3)", 0.3},
};

INSTANTIATE_TEST_SUITE_P(Sardef, FarNegativeUnion, testing::ValuesIn(k_union_cases), case_name);

} // namespace
} // namespace hf::test
