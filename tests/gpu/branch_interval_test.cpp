// Interval forms of programs whose `if` conditions differ within a box (docs/interval.md,
// "Branches that depend on the point"): both branches are taken and their states joined, on the
// CPU (Evaluator::interval) and in GLSL (hf_model_interval). For random boxes in and around
// [-2, 2]^3: every value at the box's samples lies in its interval, on the CPU and on the GPU,
// and no interval is unknown (before the join, every box where a condition differed was).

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

constexpr std::uint64_t k_seed = 20261219;
constexpr int k_boxes = 300;
constexpr int k_interior = 8;

struct BranchCase {
    const char* name;
    const char* body; // the statements of my_model(x[3], a[1]), its result included
};

const BranchCase k_cases[] = {
    {"both_branches_assign",
     "if x[1] > 0 then\n v = x[2] - 1;\n else\n v = -x[2] * x[2];\n endif;\n"
     "my_model = v - x[3] * x[3];"},
    {"one_branch_assigns", "v = 0.5;\n if x[1] * x[2] > 0.2 then\n v = 1 - x[1] * x[1];\n endif;\n"
                           "my_model = v - x[3] * x[3];"},
    {"nested",
     "if x[1] > 0 then\n if x[2] > x[1] then\n f = 1 - x[1];\n else\n f = x[2] - x[3];\n endif;\n"
     " else\n f = -1 - x[1] * x[1];\n endif;\n my_model = f;"},
    {"a_branch_fails_everywhere", "if x[1] > 0.3 then\n f = sqrt(-1 - x[2] * x[2]);\n else\n f = 1 "
                                  "- x[1] * x[1] - x[2] * x[2];\n"
                                  " endif;\n my_model = f - x[3] * x[3];"},
    {"soft_object_loop",
     "array c[4];\n c = [0.5, -0.5, 0.8, -0.2];\n sum = 0;\n i = 1;\n while i < 5 loop\n"
     " r = sqrt((x[1] - c[i])^2 + x[2]^2 + (x[3] - 0.1 * i)^2);\n if r <= 1 then\n"
     " sum = sum + (1 - r * r)^2;\n endif;\n i = i + 1;\n endloop;\n my_model = sum - 0.3;"},
    {"array_element_in_a_branch",
     "array c[3];\n c = [0, 0, 0];\n if x[3] < 0.5 then\n c[1] = x[1];\n c[2] = 0.5;\n endif;\n"
     "my_model = 1 - (x[1] - c[1])^2 - (x[2] - c[2])^2 - x[3]^2;"},
};

std::string source_of(const BranchCase& c) {
    // The array declaration, where a case has one, must come first.
    std::string body = c.body;
    std::string declaration;
    if (body.rfind("array", 0) == 0) {
        const std::size_t end = body.find(";\n") + 2;
        declaration = " " + body.substr(0, end);
        body = body.substr(end);
    }
    return "my_model(x[3], a[1])\n{\n" + declaration + " " + body + "\n}\n";
}

CompileResult compile_case(const BranchCase& c) {
    CompileOptions options;
    options.validate_glsl = false;
    return compile(SourceFile{std::string(c.name) + ".hf", source_of(c)}, options);
}

std::vector<Box> test_boxes() {
    Bbox bbox;
    bbox.min = {-2, -2, -2};
    bbox.max = {2, 2, 2};
    return random_boxes(bbox, k_boxes, k_seed);
}

bool unknown(double lo, double hi) { return std::isinf(lo) && std::isinf(hi) && lo < hi; }

class BranchInterval : public testing::TestWithParam<BranchCase> {};

TEST_P(BranchInterval, cpu_interval_contains_cpu_values_and_is_known) {
    const BranchCase& c = GetParam();
    const CompileResult compiled = compile_case(c);
    ASSERT_TRUE(compiled.ok) << source_of(c);
    Evaluator evaluator(compiled.program, {});
    HashStream hash(k_seed + 1);
    int violations = 0;
    int unknowns = 0;
    std::ostringstream report;
    for (const Box& box : test_boxes()) {
        const Interval bounds = evaluator.interval(box.lo, box.hi);
        if (unknown(bounds.lo, bounds.hi) && ++unknowns <= 3) {
            report << "unknown over [" << box.lo.x << ", " << box.hi.x << "] x [" << box.lo.y
                   << ", " << box.hi.y << "] x [" << box.lo.z << ", " << box.hi.z << "]\n";
        }
        for (const glm::dvec3& p : box_samples(box, k_interior, hash)) {
            const double v = evaluator.value(p);
            if (!std::isnan(v) && !(bounds.lo <= v && v <= bounds.hi) && ++violations <= 5) {
                report << "[" << bounds.lo << ", " << bounds.hi << "] misses " << v << " at ("
                       << p.x << ", " << p.y << ", " << p.z << ")\n";
            }
        }
    }
    std::printf("%s: %d boxes, %d unknown, %d violations\n", c.name, k_boxes, unknowns, violations);
    EXPECT_EQ(violations, 0) << report.str();
    EXPECT_EQ(unknowns, 0) << report.str();
}

TEST_P(BranchInterval, gpu_interval_contains_gpu_values_and_is_known) {
    const BranchCase& c = GetParam();
    const CompileResult compiled = compile_case(c);
    ASSERT_TRUE(compiled.ok) << source_of(c);
    ProbeBoxes boxes;
    HashStream hash(k_seed + 2);
    for (const Box& box : test_boxes()) {
        boxes.add(box, box_samples(box, k_interior, hash));
    }
    boxes.first_point.push_back(boxes.points.size());
    std::string error;
    const std::optional<ProbeValues> probed = run_probes(compiled.glsl, boxes, error);
    ASSERT_TRUE(probed) << error;
    int violations = 0;
    int unknowns = 0;
    std::ostringstream report;
    for (std::size_t b = 0; b < boxes.lo.size(); ++b) {
        const glm::vec2 bounds = probed->intervals[b];
        if (unknown(bounds.x, bounds.y) && ++unknowns <= 3) {
            report << "unknown over box " << b << "\n";
        }
        for (std::size_t i = boxes.first_point[b]; i < boxes.first_point[b + 1]; ++i) {
            const float v = probed->values[i];
            if (!std::isnan(v) && !(bounds.x <= v && v <= bounds.y) && ++violations <= 5) {
                report << "box " << b << ": [" << bounds.x << ", " << bounds.y << "] misses " << v
                       << " at (" << boxes.points[i].x << ", " << boxes.points[i].y << ", "
                       << boxes.points[i].z << ")\n";
            }
        }
    }
    std::printf("%s: %d boxes, %d unknown, %d violations\n", c.name, k_boxes, unknowns, violations);
    EXPECT_EQ(violations, 0) << report.str();
    EXPECT_EQ(unknowns, 0) << report.str();
}

std::string case_name(const testing::TestParamInfo<BranchCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Programs, BranchInterval, testing::ValuesIn(k_cases), case_name);

} // namespace
} // namespace hf::test
