// The containment guarantee of Evaluator::interval (docs/interval.md) on every model: for random
// boxes of several sizes in and around the model's box, every point value that is not NaN at the
// box's corners, centre and random interior points lies within the box's interval. Point boxes
// [p, p] of models whose built-ins all have interval forms must also be tight: known, and within
// a small tolerance of value(p).

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/checked_program.hpp"
#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "tests/gpu/model_cases.hpp"
#include "tests/interval/boxes.hpp"

namespace hf::test {
namespace {

constexpr int k_boxes = 240;
constexpr int k_interior = 8;
constexpr std::uint64_t k_seed = 20240505;
/// Largest width of a point box's interval, relative to max(1, |value|).
constexpr double k_point_tolerance = 1e-9;

void collect_builtins(const Expr& expr, std::set<const Builtin*>& used) {
    if (expr.builtin != nullptr) {
        used.insert(expr.builtin);
    }
    for (const ExprPtr& operand : expr.operands) {
        collect_builtins(*operand, used);
    }
}

void collect_builtins(const std::vector<StmtPtr>& body, std::set<const Builtin*>& used) {
    for (const StmtPtr& stmt : body) {
        for (const Expr* expr : {stmt->index.get(), stmt->value.get()}) {
            if (expr != nullptr) {
                collect_builtins(*expr, used);
            }
        }
        collect_builtins(stmt->body, used);
        collect_builtins(stmt->orelse, used);
    }
}

/// Whether every built-in the program calls has a CPU interval form.
bool fully_covered(const CheckedProgram& program) {
    std::set<const Builtin*> used;
    for (const Object& object : program.program.objects) {
        collect_builtins(object.body, used);
    }
    for (const Builtin* builtin : used) {
        if (builtin->interval == nullptr) {
            return false;
        }
    }
    return true;
}

std::string describe(const Box& box) {
    char text[256];
    std::snprintf(text, sizeof text, "[%.17g, %.17g] x [%.17g, %.17g] x [%.17g, %.17g]", box.lo.x,
                  box.hi.x, box.lo.y, box.hi.y, box.lo.z, box.hi.z);
    return text;
}

class Containment : public testing::TestWithParam<ModelCase> {};

TEST_P(Containment, point_values_lie_in_the_box_interval) {
    const ModelCase& model = GetParam();
    const CompiledCase model_case = compile_case(model, false);
    ASSERT_TRUE(model_case.error.empty()) << model_case.error;
    const CompileResult& compiled = model_case.compiled;
    Evaluator evaluator(compiled.program,
                        std::vector<double>(model_case.params.begin(), model_case.params.end()));
    const bool covered = fully_covered(*compiled.program);

    const std::vector<Box> boxes =
        random_boxes(compiled.info.bbox.value_or(Bbox{}), k_boxes, k_seed);
    HashStream hash(k_seed + 1);
    int checked = 0;
    int known = 0;
    int violations = 0;
    int loose_points = 0;
    std::ostringstream report;
    for (const Box& box : boxes) {
        const Interval bounds = evaluator.interval(box.lo, box.hi);
        ASSERT_FALSE(std::isnan(bounds.lo) || std::isnan(bounds.hi)) << describe(box);
        ASSERT_LE(bounds.lo, bounds.hi) << describe(box);
        const bool is_known = bounds.lo > -k_inf || bounds.hi < k_inf;
        known += is_known ? 1 : 0;
        for (const glm::dvec3& p : box_samples(box, k_interior, hash)) {
            const double value = evaluator.value(p);
            if (std::isnan(value)) {
                continue;
            }
            ++checked;
            if (!(bounds.lo <= value && value <= bounds.hi)) {
                if (++violations <= 5) {
                    report << "box " << describe(box) << ": [" << bounds.lo << ", " << bounds.hi
                           << "] misses f(" << p.x << ", " << p.y << ", " << p.z
                           << ") = " << value << "\n";
                }
            }
        }
        if (covered && box.lo == box.hi) {
            const double value = evaluator.value(box.lo);
            const bool tight = (bounds.lo == value && bounds.hi == value) ||
                               (is_known && bounds.hi - bounds.lo <=
                                                k_point_tolerance * std::max(1.0, std::abs(value)));
            if (!std::isnan(value) && !tight && ++loose_points <= 5) {
                report << "point box " << describe(box) << ": [" << bounds.lo << ", "
                       << bounds.hi << "] is loose around " << value << "\n";
            }
        }
    }
    std::printf("%s: %d values in %d boxes, %d boxes known%s, %d violations, %d loose points\n",
                model.name.c_str(), checked, k_boxes, known, covered ? "" : " (gives up)",
                violations, loose_points);
    EXPECT_EQ(violations, 0) << report.str();
    EXPECT_EQ(loose_points, 0) << report.str();
    EXPECT_EQ(evaluator.interval_count(), k_boxes);
}

std::string case_name(const testing::TestParamInfo<ModelCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Models, Containment, testing::ValuesIn(all_model_cases()), case_name);

TEST(ModelFolders, exist) { expect_model_folders(); }

} // namespace
} // namespace hf::test
