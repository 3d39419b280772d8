// The tape's interval evaluator: over random boxes, the point evaluator's values at points of
// the box lie in the bounds of every operation (a table over HF_TAPE_OPS, unguarded and under
// guards), failures are only where the bounds say they may be, and the give-ups stay local.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/interval_evaluator.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "tests/interval/boxes.hpp"
#include "tests/tape/hand_tape.hpp"

namespace hf::tape {
namespace {

using test::HandTape;

struct OpCase {
    std::string name;
    Tape tape;
    /// Registers hold a value at every point that does not fail (no guard): each is checked.
    bool every_register = true;
};

constexpr Op k_ops[] = {
#define HF_TAPE_LIST(name, spelling, operands, fails) Op::name,
    HF_TAPE_OPS(HF_TAPE_LIST)
#undef HF_TAPE_LIST
};

/// `op` reading the first of `args` it needs.
std::uint32_t operation(HandTape& t, Op op, const std::uint32_t (&args)[3], std::uint32_t guard) {
    const int n = operand_count(op);
    return t.op(op, n >= 1 ? args[0] : k_none, n >= 2 ? args[1] : k_none, n >= 3 ? args[2] : k_none,
                guard);
}

/// The operands of one case: the coordinates, a difference of two, or a constant.
enum class Operands { Coordinates, Difference, ConstantSecond };

Tape unguarded(Op op, Operands operands, double constant) {
    HandTape t;
    const std::uint32_t p[3] = {t.x(), t.y(), t.z()};
    std::uint32_t args[3] = {p[0], p[1], p[2]};
    if (operands == Operands::Difference) {
        args[0] = t.op(Op::Sub, p[0], p[1]);
    } else if (operands == Operands::ConstantSecond) {
        args[1] = t.constant(constant);
    }
    if (op == Op::Constant) {
        return t.finish(t.constant(constant));
    }
    return t.finish(operation(t, op, args, k_none));
}

/// `op` under the path condition z > 0 (and y < 1 nested), joined with 0.5 by a Select.
Tape guarded(Op op, bool nested) {
    HandTape t;
    const std::uint32_t p[3] = {t.x(), t.y(), t.z()};
    std::uint32_t guard = t.op(Op::Less, t.constant(0.0), p[2]);
    if (nested) {
        guard = t.op(Op::And, guard, t.op(Op::Less, p[1], t.constant(1.0)));
    }
    const std::uint32_t v = operation(t, op, p, guard);
    const std::uint32_t w = t.op(Op::Add, v, t.constant(0.25));
    const std::uint32_t inner = t.op(Op::Sqrt, w, tape::k_none, tape::k_none, guard);
    return t.finish(t.op(Op::Select, guard, t.op(Op::Sub, inner, w), t.constant(0.5)));
}

std::vector<OpCase> op_cases() {
    std::vector<OpCase> cases;
    for (const Op op : k_ops) {
        const std::string name = op_name(op);
        cases.push_back({name, unguarded(op, Operands::Coordinates, 0.75)});
        if (operand_count(op) >= 1) {
            cases.push_back({name + " of x - y", unguarded(op, Operands::Difference, 0.0)});
        }
        if (operand_count(op) >= 2) {
            for (const double c : {2.0, 3.0, -1.0, -2.0, 0.5, 0.0, 1.5, 1e-7}) {
                cases.push_back({name + " with b = " + std::to_string(c),
                                 unguarded(op, Operands::ConstantSecond, c)});
            }
        }
        if (can_fail(op)) {
            cases.push_back({name + " under a guard", guarded(op, false), false});
            cases.push_back({name + " under a nested guard", guarded(op, true), false});
        }
    }
    return cases;
}

/// Every check of one tape over `boxes`; the first failure's text in `first`.
int count_violations(const Tape& tape, bool every_register, const std::vector<test::Box>& boxes,
                     std::string& first) {
    PointEvaluator points(tape);
    IntervalEvaluator boxes_evaluator(tape);
    test::HashStream hash(7);
    int violations = 0;
    const auto violation = [&](const std::string& what, const test::Box& box, const glm::dvec3& p) {
        if (violations++ == 0) {
            first = what + " over box (" + std::to_string(box.lo.x) + " " +
                    std::to_string(box.lo.y) + " " + std::to_string(box.lo.z) + ") (" +
                    std::to_string(box.hi.x) + " " + std::to_string(box.hi.y) + " " +
                    std::to_string(box.hi.z) + ") at (" + std::to_string(p.x) + " " +
                    std::to_string(p.y) + " " + std::to_string(p.z) + ")\n" + dump(tape);
        }
    };
    for (const test::Box& box : boxes) {
        const Interval field = boxes_evaluator.interval(box.lo, box.hi);
        const auto bounds = boxes_evaluator.registers();
        for (const glm::dvec3& p : test::box_samples(box, 8, hash)) {
            const double v = points.value(p);
            const bool failed = points.last_error() != nullptr;
            if (!failed && !std::isnan(v) && !(field.lo <= v && v <= field.hi)) {
                violation("field " + std::to_string(v) + " outside [" + std::to_string(field.lo) +
                              ", " + std::to_string(field.hi) + "]",
                          box, p);
            }
            if (boxes_evaluator.all_failed() && !failed) {
                violation("all_failed but the point does not fail", box, p);
            }
            const auto regs = points.registers();
            for (std::size_t i = 0; i < tape.instructions.size(); ++i) {
                const Instruction& in = tape.instructions[i];
                const Interval r = bounds[i].value;
                if (every_register && !failed && !std::isnan(regs[i]) &&
                    !(r.lo <= regs[i] && regs[i] <= r.hi)) {
                    violation("register r" + std::to_string(i) + " = " + std::to_string(regs[i]) +
                                  " outside [" + std::to_string(r.lo) + ", " +
                                  std::to_string(r.hi) + "]",
                              box, p);
                }
                if (!can_fail(in.op)) {
                    continue;
                }
                const auto at = [&](std::uint32_t k) { return k == k_none ? 0.0 : regs[k]; };
                const char* error = nullptr;
                apply(in.op, in.constant, at(in.a), at(in.b), at(in.c), error);
                const bool counts =
                    error != nullptr && (in.guard == k_none || ops::truthy(regs[in.guard]));
                if (counts && !bounds[i].may_fail) {
                    violation("r" + std::to_string(i) + " fails but may_fail is false", box, p);
                }
                if (!failed && bounds[i].surely_fails) {
                    violation("r" + std::to_string(i) + " surely_fails, the point does not", box,
                              p);
                }
            }
        }
    }
    return violations;
}

TEST(TapeInterval, EveryOperationHoldsThePointValues) {
    Bbox region;
    region.min = {-2.5, -2.5, -2.5};
    region.max = {2.5, 2.5, 2.5};
    const std::vector<test::Box> boxes = test::random_boxes(region, 240, 12);
    const std::vector<OpCase> cases = op_cases();
    EXPECT_GT(cases.size(), 100u);
    for (const OpCase& c : cases) {
        std::string first;
        EXPECT_EQ(count_violations(c.tape, c.every_register, boxes, first), 0)
            << c.name << ": " << first;
    }
}

TEST(TapeInterval, EveryOperationHasACase) {
    std::vector<char> seen(std::size(k_ops), 0);
    for (const OpCase& c : op_cases()) {
        for (const Instruction& in : c.tape.instructions) {
            seen[static_cast<std::size_t>(in.op)] = 1;
        }
    }
    for (std::size_t k = 0; k < seen.size(); ++k) {
        EXPECT_TRUE(seen[k]) << op_name(k_ops[k]);
    }
}

TEST(TapeInterval, AGiveUpIsUnknownForItsRegisterOnly) {
    HandTape t;
    const std::uint32_t x = t.x();
    const std::uint32_t y = t.y();
    const std::uint32_t power = t.op(Op::Pow, x, y); // a varying exponent: the form gives up
    const std::uint32_t inf = t.constant(k_inf);
    const std::uint32_t nan = t.op(Op::Sub, inf, inf); // NaN bounds
    const std::uint32_t field = t.op(Op::Sub, t.constant(1.0), t.op(Op::Square, x));
    const Tape tape = t.finish(field);
    IntervalEvaluator evaluator(tape);
    const Interval r = evaluator.interval({0.5, 1.0, 0.0}, {1.0, 2.0, 1.0});
    EXPECT_EQ(evaluator.registers()[power].value.lo, -k_inf);
    EXPECT_EQ(evaluator.registers()[power].value.hi, k_inf);
    EXPECT_EQ(evaluator.registers()[nan].value.lo, -k_inf);
    EXPECT_EQ(evaluator.registers()[nan].value.hi, k_inf);
    EXPECT_NEAR(r.lo, 0.0, 1e-12);
    EXPECT_NEAR(r.hi, 0.75, 1e-12);
}

TEST(TapeInterval, ABoxWhereEveryPointFails) {
    HandTape t;
    const std::uint32_t x = t.x();
    const std::uint32_t root = t.op(Op::Sqrt, t.op(Op::Sub, x, t.constant(10.0)));
    const Tape tape = t.finish(t.op(Op::Add, root, t.constant(1.0)));
    IntervalEvaluator evaluator(tape);
    const Interval r = evaluator.interval({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
    EXPECT_TRUE(evaluator.all_failed());
    EXPECT_TRUE(evaluator.registers()[root].surely_fails);
    EXPECT_EQ(r.lo, -k_inf);
    EXPECT_EQ(r.hi, -k_inf);
    // Where x >= 10 some points have a value.
    const Interval part = evaluator.interval({9.0, 0.0, 0.0}, {11.0, 1.0, 1.0});
    EXPECT_FALSE(evaluator.all_failed());
    EXPECT_TRUE(evaluator.registers()[root].may_fail);
    EXPECT_NEAR(part.lo, 1.0, 1e-12);
}

TEST(TapeInterval, AGuardedFailureCountsOnlyWhereItsGuardMayHold) {
    // if (x > 2) v = sqrt(x - 5) else v = -1: over x in [0, 1] the guard is false.
    HandTape t;
    const std::uint32_t x = t.x();
    const std::uint32_t guard = t.op(Op::Less, t.constant(2.0), x);
    const std::uint32_t root =
        t.op(Op::Sqrt, t.op(Op::Sub, x, t.constant(5.0)), k_none, k_none, guard);
    const Tape tape = t.finish(t.op(Op::Select, guard, root, t.constant(-1.0)));
    IntervalEvaluator evaluator(tape);
    const Interval r = evaluator.interval({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
    EXPECT_FALSE(evaluator.registers()[root].may_fail);
    EXPECT_TRUE(evaluator.registers()[root].no_value);
    EXPECT_FALSE(evaluator.all_failed());
    EXPECT_EQ(r.lo, -1.0);
    EXPECT_EQ(r.hi, -1.0);
    // x in [0, 3]: the guard differs, sqrt fails wherever it holds: only the else branch has a
    // value.
    const Interval both = evaluator.interval({0.0, 0.0, 0.0}, {3.0, 1.0, 1.0});
    EXPECT_TRUE(evaluator.registers()[root].may_fail);
    EXPECT_FALSE(evaluator.registers()[root].surely_fails);
    EXPECT_EQ(both.lo, -1.0);
    EXPECT_EQ(both.hi, -1.0);
}

TEST(TapeInterval, ASelectTakesTheDecidedOperandElseTheHull) {
    HandTape t;
    const std::uint32_t x = t.x();
    const std::uint32_t condition = t.op(Op::Less, x, t.constant(0.0));
    const Tape tape =
        t.finish(t.op(Op::Select, condition, t.constant(1.0), t.op(Op::Add, x, t.constant(2.0))));
    IntervalEvaluator evaluator(tape);
    const Interval left = evaluator.interval({-2.0, 0.0, 0.0}, {-1.0, 0.0, 0.0});
    EXPECT_EQ(left.lo, 1.0);
    EXPECT_EQ(left.hi, 1.0);
    const Interval across = evaluator.interval({-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
    EXPECT_NEAR(across.lo, 1.0, 1e-12);
    EXPECT_NEAR(across.hi, 3.0, 1e-12);
}

} // namespace
} // namespace hf::tape
