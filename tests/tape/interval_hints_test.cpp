// Interval hints (docs/tape.md "Interval hints"): over random boxes the hinted bounds of library
// calls lie inside the unhinted bounds, the built-in's own interval form and the tree
// evaluator's interval, and hold the point values; the simplifier keeps a hint whose registers
// stay and drops it otherwise.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/compile.hpp"
#include "hf2glsl/evaluator.hpp"
#include "hf2glsl/tape/interval_evaluator.hpp"
#include "hf2glsl/tape/lower.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "hf2glsl/tape/simplify.hpp"
#include "tests/interval/boxes.hpp"

namespace hf::tape {
namespace {

struct Lowered {
    std::shared_ptr<const CheckedProgram> program;
    Tape tape;
};

Lowered lower_body(const std::string& body) {
    const std::string text = "my_model(x[3], a[1]) {\narray c[3]; array d[3];\n"
                             "c = [0.5, -0.25, 0.1]; d = [-0.5, 0.3, 0];\n" +
                             body + "\n}\n";
    CompileOptions options;
    options.emit_glsl = false;
    const CompileResult result = compile(SourceFile{"test.hf", text}, options);
    EXPECT_TRUE(result.ok) << format_diagnostics(SourceFile{"test.hf", text}, result.diagnostics);
    if (!result.ok) {
        return {};
    }
    LowerResult lowered = lower(*result.program, {});
    EXPECT_TRUE(lowered.tape) << lowered.reason;
    return {result.program, lowered.tape ? *lowered.tape : Tape{}};
}

bool inside(Interval inner, Interval outer) { return outer.lo <= inner.lo && inner.hi <= outer.hi; }

std::string text(Interval v) {
    return "[" + std::to_string(v.lo) + ", " + std::to_string(v.hi) + "]";
}

/// The built-in's interval form over the bounds `registers` gives the hint's operands.
Interval form(const IntervalHint& hint, const RegisterFile& registers) {
    std::vector<Interval> values;
    for (const HintOperand& operand : hint.operands) {
        values.push_back(operand.reg == k_none ? iv::point(operand.constant)
                                               : registers[operand.reg].value);
    }
    std::vector<IntervalArg> args;
    std::size_t at = 0;
    for (std::size_t k = 0; k < hint.lengths.size(); ++k) {
        args.push_back(
            hint.builtin->params[k].kind == ArgKind::Real
                ? IntervalArg{values[at], nullptr, 0}
                : IntervalArg{{}, values.data() + at, static_cast<int>(hint.lengths[k])});
        at += hint.lengths[k];
    }
    IntervalStatus status;
    const Interval v = hint.builtin->interval(args, status);
    return status.failed() ? k_unknown_interval : v;
}

struct HintCase {
    const char* name;
    const char* body;
    /// The expansion's own bounds are looser on some boxes (not the ellipsoid's sum of squares,
    /// nor the blend of a plane and an ellipsoid).
    bool tighter;
};

class HintedCall : public ::testing::TestWithParam<HintCase> {};

TEST_P(HintedCall, IsInsideTheUnhintedTheFormAndTheTreeAndHoldsThePoints) {
    const Lowered model = lower_body(GetParam().body);
    ASSERT_FALSE(model.tape.instructions.empty());
    ASSERT_FALSE(model.tape.hints.empty());
    Tape bare = model.tape;
    bare.hints.clear();
    IntervalEvaluator hinted(model.tape);
    IntervalEvaluator unhinted(bare);
    PointEvaluator points(model.tape);
    Evaluator tree(model.program, {});
    test::HashStream hash(7);
    int tighter = 0;
    const auto boxes = test::random_boxes(Bbox{{-3, -3, -3}, {3, 3, 3}}, 200, 11);
    for (const test::Box& box : boxes) {
        const Interval with = hinted.interval(box.lo, box.hi);
        const Interval without = unhinted.interval(box.lo, box.hi);
        const Interval from_tree = tree.interval(box.lo, box.hi);
        ASSERT_TRUE(inside(with, without)) << text(with) << " against " << text(without);
        // The same up to rounding: the tape's x[1] - 0.2 is another widening than the tree's.
        ASSERT_TRUE(inside(with, iv::widen(from_tree)))
            << text(with) << " against the tree's " << text(from_tree);
        tighter += with.hi - with.lo < without.hi - without.lo ? 1 : 0;
        for (const IntervalHint& hint : model.tape.hints) {
            const Interval v = hinted.registers()[hint.result].value;
            const Interval own = form(hint, hinted.registers());
            ASSERT_TRUE(inside(v, own))
                << hint.result << ": " << text(v) << " against " << text(own);
        }
        for (const glm::dvec3& p : test::box_samples(box, 8, hash)) {
            const double value = points.value(p);
            ASSERT_TRUE(std::isnan(value) || (with.lo <= value && value <= with.hi))
                << value << " outside " << text(with);
            for (const IntervalHint& hint : model.tape.hints) {
                const double r = points.registers()[hint.result];
                const Interval v = hinted.registers()[hint.result].value;
                ASSERT_TRUE(std::isnan(r) || (v.lo <= r && r <= v.hi))
                    << "register " << hint.result << ": " << r << " outside " << text(v);
            }
        }
    }
    // The point of the hints: some boxes are tighter.
    EXPECT_EQ(tighter > 0, GetParam().tighter) << tighter;
}

INSTANTIATE_TEST_SUITE_P(
    Library, HintedCall,
    testing::Values(
        HintCase{"torus", "my_model = hfTorusZ(x, c, 1.5, 0.5);", true},
        HintCase{"ellipsoid", "my_model = hfEllipsoid(x, c, 1, 2, 0.5);", false},
        HintCase{"blend_sphere_torus",
                 "my_model = hfBlendUni(hfSphere(x, c, 1), hfTorusX(x, d, 1, 0.3), 1, 0.5, 2);",
                 true},
        HintCase{"blend_plane_ellipsoid",
                 "my_model = hfBlendUni(x[1] - 0.2, hfEllipsoid(x, d, 1, 0.5, 0.7), 0.5, 1, 1);",
                 false}),
    [](const testing::TestParamInfo<HintCase>& c) { return std::string(c.param.name); });

TEST(IntervalHints, AreSortedAndNamedForTheirCalls) {
    const Lowered model =
        lower_body("my_model = hfBlendUni(hfSphere(x, c, 1), hfTorusZ(x, d, 1, 0.3), 1, 1, 1);");
    ASSERT_EQ(model.tape.hints.size(), 3u);
    EXPECT_EQ(model.tape.hints.back().builtin->name, "hfblenduni");
    EXPECT_EQ(model.tape.hints.back().result, model.tape.field);
    EXPECT_EQ(model.tape.hints.back().lengths, (std::vector<std::uint32_t>{1, 1, 1, 1, 1}));
    for (std::size_t k = 1; k < model.tape.hints.size(); ++k) {
        EXPECT_LT(model.tape.hints[k - 1].result, model.tape.hints[k].result);
    }
    // hfSphere(x, c, 1): x's registers, c and R constants.
    const IntervalHint& sphere = model.tape.hints.front().builtin->name == "hfsphere"
                                     ? model.tape.hints.front()
                                     : model.tape.hints[1];
    EXPECT_EQ(sphere.lengths, (std::vector<std::uint32_t>{3, 3, 1}));
    EXPECT_NE(sphere.operands[0].reg, k_none);
    EXPECT_EQ(sphere.operands[3].reg, k_none);
    EXPECT_EQ(sphere.operands[3].constant, 0.5);
}

TEST(IntervalHints, NoneForTransformationsOrConstantCalls) {
    const Lowered shifted = lower_body("my_model = hfShift3D(x, 1, 0, 0) + hfSphere(c, d, 1);");
    EXPECT_TRUE(shifted.tape.hints.empty());
}

// Where every register of a hint stays, the simplified tape has it renumbered, and its bounds
// there are the original's; where the box decides the call, it goes with it.
TEST(IntervalHints, TheSimplifierKeepsThemWhereTheirRegistersStay) {
    const Lowered model =
        lower_body("my_model = hfTorusZ(x, c, 1.5, 0.5) | hfEllipsoid(x, d, 0.4, 0.3, 0.2);");
    ASSERT_EQ(model.tape.hints.size(), 2u);
    Simplifier simplifier(model.tape);
    // Across the torus's surface, away from the ellipsoid (which is surely outside): the union
    // is the torus alone.
    const glm::dvec3 lo(2.3, -0.3, 0.0);
    const glm::dvec3 hi(2.7, -0.2, 0.2);
    const Tape& near_torus = simplifier.simplify(lo, hi);
    ASSERT_EQ(near_torus.hints.size(), 1u);
    const IntervalHint& kept = near_torus.hints[0];
    EXPECT_EQ(kept.builtin->name, "hftorusz");
    EXPECT_EQ(kept.result, near_torus.field);
    for (const HintOperand& operand : kept.operands) {
        EXPECT_TRUE(operand.reg == k_none || operand.reg < kept.result);
    }
    // The torus's bounds there are the original's.
    const auto torus =
        std::find_if(model.tape.hints.begin(), model.tape.hints.end(),
                     [&](const IntervalHint& h) { return h.builtin == kept.builtin; });
    ASSERT_NE(torus, model.tape.hints.end());
    IntervalEvaluator original(model.tape);
    IntervalEvaluator shortened(near_torus);
    original.interval(lo, hi);
    shortened.interval(lo, hi);
    const Interval a = original.registers()[torus->result].value;
    const Interval b = shortened.registers()[kept.result].value;
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
    // Far from both: the field is decided, no hint stays.
    const Tape& far = simplifier.simplify({5, 5, 5}, {5.5, 5.5, 5.5});
    EXPECT_TRUE(far.hints.empty());
}

// An operand that a Select the box decides replaces: the hint reads the register the Select
// takes, renumbered.
TEST(IntervalHints, TheSimplifierRenumbersAnOperandToItsReplacement) {
    const Lowered model = lower_body("if x[1] > 0 then f = x[2]; else f = x[3]; endif;\n"
                                     "my_model = hfBlendUni(f, x[1] - 0.5, 0.1, 1, 1);");
    ASSERT_EQ(model.tape.hints.size(), 1u);
    Simplifier simplifier(model.tape);
    const glm::dvec3 lo(0.2, -0.5, 1.0);
    const glm::dvec3 hi(0.4, 0.0, 2.0);
    const Tape& simplified = simplifier.simplify(lo, hi);
    ASSERT_EQ(simplified.hints.size(), 1u);
    const HintOperand f = simplified.hints[0].operands[0];
    ASSERT_NE(f.reg, k_none);
    EXPECT_EQ(simplified.instructions[f.reg].op, Op::Y);
    EXPECT_EQ(simplified.hints[0].result, simplified.field);
    IntervalEvaluator original(model.tape);
    IntervalEvaluator shortened(simplified);
    const Interval a = original.interval(lo, hi);
    const Interval b = shortened.interval(lo, hi);
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
}

} // namespace
} // namespace hf::tape
