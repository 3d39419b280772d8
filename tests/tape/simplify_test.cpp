// The per-box simplification: over random boxes, the simplified tape has the original's sign at
// points of the box (failures included), its intervals over sub-boxes prove no wrong sign, and
// it is short where the box meets few of many spheres.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include "hf2glsl/tape/interval_evaluator.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "hf2glsl/tape/simplify.hpp"
#include "tests/interval/boxes.hpp"
#include "tests/tape/hand_tape.hpp"

namespace hf::tape {
namespace {

using test::Box;
using test::HandTape;

/// Spheres of a tape under construction: hashed centres in [-1, 1]^3, radii in [0.1, 0.3].
class Spheres {
  public:
    explicit Spheres(HandTape& t) : t_(t), p_{t.x(), t.y(), t.z()}, hash_(3) {}
    std::uint32_t one(double radius_scale = 1.0) {
        const glm::dvec3 c(2.0 * hash_.next() - 1.0, 2.0 * hash_.next() - 1.0,
                           2.0 * hash_.next() - 1.0);
        return t_.sphere(p_, c, radius_scale * (0.1 + 0.2 * hash_.next()));
    }
    /// `count` spheres joined by `op`.
    std::uint32_t chain(Op op, int count, double radius_scale = 1.0) {
        std::vector<std::uint32_t> parts;
        for (int k = 0; k < count; ++k) {
            parts.push_back(one(radius_scale));
        }
        return t_.chain(op, parts);
    }
    std::uint32_t x() const { return p_[0]; }
    std::uint32_t y() const { return p_[1]; }
    std::uint32_t z() const { return p_[2]; }

  private:
    HandTape& t_;
    std::uint32_t p_[3];
    test::HashStream hash_;
};

/// The union of 100 spheres of radius 0.15 to 0.23 on a 5 x 5 x 4 grid 0.5 apart (none meet);
/// `centres` receives their centres.
Tape grid_union(std::vector<glm::dvec3>* centres) {
    HandTape t;
    const std::uint32_t p[3] = {t.x(), t.y(), t.z()};
    test::HashStream hash(5);
    std::vector<std::uint32_t> parts;
    for (int i = 0; i < 100; ++i) {
        const glm::dvec3 c(-1.0 + 0.5 * (i % 5), -1.0 + 0.5 * (i / 5 % 5), -0.75 + 0.5 * (i / 25));
        parts.push_back(t.sphere(p, c, 0.15 + 0.08 * hash.next()));
        if (centres != nullptr) {
            centres->push_back(c);
        }
    }
    return t.finish(t.chain(Op::Union, parts));
}

struct SignCase {
    std::string name;
    Tape tape;
};

std::vector<SignCase> sign_cases() {
    std::vector<SignCase> cases;
    cases.push_back({"grid union", grid_union(nullptr)});
    {
        HandTape t;
        Spheres s(t);
        cases.push_back({"random union", t.finish(s.chain(Op::Union, 100))});
    }
    {
        // ((A | ...) \ (B | ...)) & C, max'd with a min of two.
        HandTape t;
        Spheres s(t);
        const std::uint32_t a = s.chain(Op::Union, 20, 2.0);
        const std::uint32_t b = s.chain(Op::Union, 10);
        const std::uint32_t cut = t.op(Op::Intersection, t.op(Op::Subtraction, a, b), s.one(5.0));
        const std::uint32_t pair = t.op(Op::Min, s.one(3.0), s.one(3.0));
        cases.push_back({"nested", t.finish(t.op(Op::Max, cut, pair))});
    }
    {
        HandTape t;
        Spheres s(t);
        const std::uint32_t left = s.chain(Op::Union, 30);
        const std::uint32_t right = s.chain(Op::Intersection, 5, 6.0);
        const std::uint32_t condition = t.op(Op::Less, s.x(), t.constant(0.0));
        cases.push_back({"select", t.finish(t.op(Op::Select, condition, left, right))});
    }
    {
        // a \ (-b) is a & b: the subtrahend's negation flips its sign use back.
        HandTape t;
        Spheres s(t);
        const std::uint32_t a = s.chain(Op::Union, 20, 2.0);
        const std::uint32_t b = t.op(Op::Neg, s.chain(Op::Union, 20, 2.0));
        cases.push_back({"negated subtrahend", t.finish(t.op(Op::Subtraction, a, b))});
    }
    {
        // if (x > 0) u = 0.5 - sqrt(x - 0.5) else u = -1: fails for 0 < x < 0.5.
        HandTape t;
        Spheres s(t);
        // The sphere of radius 0.9 holds boxes where the sqrt fails at some points only.
        const std::uint32_t p[3] = {s.x(), s.y(), s.z()};
        const std::uint32_t spheres =
            t.op(Op::Union, s.chain(Op::Union, 30), t.sphere(p, glm::dvec3(0.0), 0.9));
        const std::uint32_t guard = t.op(Op::Less, t.constant(0.0), s.x());
        const std::uint32_t root =
            t.op(Op::Sqrt, t.op(Op::Sub, s.x(), t.constant(0.5)), k_none, k_none, guard);
        const std::uint32_t branch =
            t.op(Op::Select, guard, t.op(Op::Sub, t.constant(0.5), root), t.constant(-1.0));
        cases.push_back({"failing sqrt on a branch", t.finish(t.op(Op::Union, spheres, branch))});
    }
    {
        // A sphere read by a union and as a divisor (fails within EPS of its surface).
        HandTape t;
        Spheres s(t);
        const std::uint32_t shared = s.one(3.0);
        const std::uint32_t spheres = t.op(Op::Union, s.chain(Op::Union, 20), shared);
        const std::uint32_t quotient = t.op(Op::Div, t.constant(1e-3), shared);
        cases.push_back({"shared divisor", t.finish(t.op(Op::Union, spheres, quotient))});
    }
    {
        // y < 0 ? (x + 0.3) ^ 0.5 : sphere: the power is >= 0 where it has a value, a 1 in a
        // sign use, that still fails for x < -0.3.
        HandTape t;
        const std::uint32_t p[3] = {t.x(), t.y(), t.z()};
        const std::uint32_t root =
            t.op(Op::Pow, t.op(Op::Add, p[0], t.constant(0.3)), t.constant(0.5));
        const std::uint32_t sphere = t.sphere(p, glm::dvec3(0.0), 0.9);
        const std::uint32_t condition = t.op(Op::Less, p[1], t.constant(0.0));
        cases.push_back(
            {"a power read for its sign", t.finish(t.op(Op::Select, condition, root, sphere))});
    }
    // A coordinate as an operand, 0 on the faces of the boxes of sign_boxes(): the sign of
    // a \ x at x = 0 is a's (-0 >= 0), of a | x a's or 0's.
    for (const Op op : {Op::Union, Op::Intersection, Op::Subtraction, Op::Max, Op::Min}) {
        for (const double radius : {0.3, 3.0}) {
            for (int axis = 0; axis < 3; ++axis) {
                HandTape t;
                const std::uint32_t p[3] = {t.x(), t.y(), t.z()};
                const std::uint32_t sphere = t.sphere(p, glm::dvec3(0.2, -0.1, 0.1), radius);
                cases.push_back({std::string("zeros: ") + op_name(op) + " of a sphere of radius " +
                                     std::to_string(radius) + " and axis " + std::to_string(axis),
                                 t.finish(t.op(op, sphere, p[axis]))});
            }
        }
    }
    return cases;
}

/// Random boxes over [-1.2, 1.2]^3, and boxes with faces on the coordinate planes.
std::vector<Box> sign_boxes() {
    Bbox region;
    region.min = {-1.2, -1.2, -1.2};
    region.max = {1.2, 1.2, 1.2};
    std::vector<Box> boxes = test::random_boxes(region, 150, 21);
    for (const double lo : {-1.0, -0.5, 0.0}) {
        for (const double hi : {0.0, 0.5}) {
            if (lo < hi) {
                boxes.push_back({glm::dvec3(lo), glm::dvec3(hi)});
                boxes.push_back({glm::dvec3(lo, -0.3, lo), glm::dvec3(hi, 0.2, hi)});
            }
        }
    }
    return boxes;
}

bool inside(PointEvaluator& evaluator, const glm::dvec3& p) {
    const double v = evaluator.value(p);
    return evaluator.last_error() == nullptr && v >= 0.0;
}

/// The eight octants of `box` and one hashed sub-box.
std::vector<Box> sub_boxes(const Box& box, test::HashStream& hash) {
    std::vector<Box> subs;
    const glm::dvec3 mid = 0.5 * (box.lo + box.hi);
    for (int k = 0; k < 8; ++k) {
        Box sub = box;
        for (int axis = 0; axis < 3; ++axis) {
            ((k >> axis & 1) != 0 ? sub.lo : sub.hi)[axis] = mid[axis];
        }
        subs.push_back(sub);
    }
    const glm::dvec3 a(hash.next(), hash.next(), hash.next());
    const glm::dvec3 b(hash.next(), hash.next(), hash.next());
    const glm::dvec3 e = box.hi - box.lo;
    subs.push_back({box.lo + glm::min(a, b) * e, box.lo + glm::max(a, b) * e});
    return subs;
}

TEST(TapeSimplify, KeepsTheSignAtPointsAndOverSubBoxes) {
    const std::vector<Box> boxes = sign_boxes();
    for (const SignCase& c : sign_cases()) {
        SCOPED_TRACE(c.name);
        Simplifier simplifier(c.tape);
        PointEvaluator original(c.tape);
        IntervalEvaluator whole(c.tape);
        test::HashStream hash(11);
        int sign_errors = 0;
        int interval_errors = 0;
        std::string first;
        std::size_t kept = 0;
        for (const Box& box : boxes) {
            const Tape simplified = simplifier.simplify(box.lo, box.hi);
            kept += simplifier.kept();
            EXPECT_LE(simplifier.kept(), c.tape.instructions.size());
            PointEvaluator points(simplified);
            IntervalEvaluator intervals(simplified);
            for (const glm::dvec3& p : test::box_samples(box, 16, hash)) {
                if (inside(original, p) != inside(points, p)) {
                    if (sign_errors++ == 0) {
                        first = "sign differs at (" + std::to_string(p.x) + " " +
                                std::to_string(p.y) + " " + std::to_string(p.z) + ")\n" +
                                dump(simplified);
                    }
                }
            }
            for (const Box& sub : sub_boxes(box, hash)) {
                const Interval r = intervals.interval(sub.lo, sub.hi);
                const Interval o = whole.interval(sub.lo, sub.hi);
                if (!whole.all_failed() &&
                    ((r.hi < 0.0 && o.lo >= 0.0) || (r.lo >= 0.0 && o.hi < 0.0))) {
                    if (interval_errors++ == 0 && first.empty()) {
                        first = "sub-box interval [" + std::to_string(r.lo) + ", " +
                                std::to_string(r.hi) + "] against the original's [" +
                                std::to_string(o.lo) + ", " + std::to_string(o.hi) + "]";
                    }
                }
                for (const glm::dvec3& p : test::box_samples(sub, 4, hash)) {
                    const double v = original.value(p);
                    const bool failed = original.last_error() != nullptr || std::isnan(v);
                    if ((r.hi < 0.0 && !failed && v >= 0.0) ||
                        (r.lo >= 0.0 && !failed && v < 0.0)) {
                        if (interval_errors++ == 0 && first.empty()) {
                            first = "sub-box interval [" + std::to_string(r.lo) + ", " +
                                    std::to_string(r.hi) + "] against " + std::to_string(v);
                        }
                    }
                }
            }
        }
        EXPECT_EQ(sign_errors, 0) << first;
        EXPECT_EQ(interval_errors, 0) << first;
        std::printf("%s: %zu instructions, %.1f kept on average over %zu boxes\n", c.name.c_str(),
                    c.tape.instructions.size(), static_cast<double>(kept) / boxes.size(),
                    boxes.size());
    }
}

TEST(TapeSimplify, AUnionOfManySpheresOverABoxThatMeetsOneIsShort) {
    std::vector<glm::dvec3> centres;
    const Tape tape = grid_union(&centres);
    Simplifier simplifier(tape);
    std::size_t most = 0;
    for (const glm::dvec3& c : centres) {
        const Tape& simplified = simplifier.simplify(c - 0.2, c + 0.2);
        most = std::max(most, simplifier.kept());
        // The sphere's 13 instructions and the 3 coordinates.
        EXPECT_LE(simplified.instructions.size(), 16u);
    }
    // Measured: 16 of 1402 (1.1%).
    EXPECT_LE(most * 50, tape.instructions.size()) << most << " of " << tape.instructions.size();
    // A box between the spheres meets none: the field is the constant -1.
    const Tape& empty = simplifier.simplify({-0.8, -0.8, -0.55}, {-0.7, -0.7, -0.45});
    EXPECT_EQ(simplifier.kept(), 0u);
    ASSERT_EQ(empty.instructions.size(), 1u);
    EXPECT_EQ(empty.instructions[0].constant, -1.0);
}

TEST(TapeSimplify, ReusesItsResultBetweenCalls) {
    // The tile tapes and the CPU marching simplify once per tile: no call allocates, the result
    // of every call is the same buffer, from the whole tape down to one constant.
    std::vector<glm::dvec3> centres;
    const Tape tape = grid_union(&centres);
    Simplifier simplifier(tape);
    const Instruction* const buffer =
        simplifier.simplify(glm::dvec3(-1.2), glm::dvec3(1.2)).instructions.data();
    for (const glm::dvec3& c : centres) {
        EXPECT_EQ(simplifier.simplify(c - 0.2, c + 0.2).instructions.data(), buffer);
    }
    // A box inside a sphere: the field is the constant 1, the only instruction.
    const Tape& inside = simplifier.simplify(centres[0] - 0.05, centres[0] + 0.05);
    EXPECT_EQ(inside.instructions.data(), buffer);
    ASSERT_EQ(inside.instructions.size(), 1u) << dump(inside);
    EXPECT_EQ(inside.instructions[0].constant, 1.0);
    EXPECT_EQ(inside.field, 0u);
    EXPECT_EQ(simplifier.simplify(glm::dvec3(-1.2), glm::dvec3(1.2)).instructions.data(), buffer);
}

TEST(TapeSimplify, KeepsAFailureThatMayCountAndDropsAGuardThatIsDecided) {
    // union(sphere, if (x > 0) sqrt(x - 0.5) - 2 else -1): over x in [0.1, 0.3] the guard is
    // true and sqrt fails everywhere; over x in [-1, -0.5] it is false; over [0.6, 0.9] the
    // sqrt cannot fail, the branch is below 0 and the sphere alone is left.
    HandTape t;
    Spheres s(t);
    const std::uint32_t sphere = s.one(10.0);
    const std::uint32_t guard = t.op(Op::Less, t.constant(0.0), s.x());
    const std::uint32_t root =
        t.op(Op::Sqrt, t.op(Op::Sub, s.x(), t.constant(0.5)), k_none, k_none, guard);
    const std::uint32_t branch =
        t.op(Op::Select, guard, t.op(Op::Sub, root, t.constant(2.0)), t.constant(-1.0));
    const Tape tape = t.finish(t.op(Op::Union, sphere, branch));
    Simplifier simplifier(tape);

    const Tape& failing = simplifier.simplify({0.1, 0.0, 0.0}, {0.3, 0.1, 0.1});
    ASSERT_EQ(failing.instructions.size(), 1u) << dump(failing);
    EXPECT_EQ(failing.instructions[0].constant, -1.0);

    const Tape& across = simplifier.simplify({-0.2, 0.0, 0.0}, {0.7, 0.1, 0.1});
    std::size_t guarded = 0;
    for (const Instruction& in : across.instructions) {
        guarded += in.op == Op::Sqrt && in.guard != k_none ? 1 : 0;
    }
    EXPECT_EQ(guarded, 1u) << dump(across);

    const Tape& safe = simplifier.simplify({0.6, 0.0, 0.0}, {0.9, 0.1, 0.1});
    for (const Instruction& in : safe.instructions) {
        EXPECT_NE(in.op, Op::Sqrt) << dump(safe);
        EXPECT_NE(in.op, Op::Union) << dump(safe);
    }
}

TEST(TapeSimplify, AnErrorThatIsPossibleKeepsItsFalseGuard) {
    // sphere - 0 * sqrt(y) under the guard x < -5, false in the box, where y < 0 at some points:
    // the sqrt stays for its value and keeps its guard (without it, it would fail for y < 0). The
    // lowering gives no such tape (its guarded values reach the field only through the Select
    // of their condition, which is decided here); the guard is kept all the same.
    HandTape t;
    const std::uint32_t p[3] = {t.x(), t.y(), t.z()};
    const std::uint32_t guard = t.op(Op::Less, p[0], t.constant(-5.0));
    const std::uint32_t root = t.op(Op::Sqrt, p[1], k_none, k_none, guard);
    const std::uint32_t sphere = t.sphere(p, glm::dvec3(0.0), 0.9);
    const Tape tape = t.finish(t.op(Op::Sub, sphere, t.op(Op::Mul, t.constant(0.0), root)));
    const Tape simplified = simplify(tape, glm::dvec3(-1.0), glm::dvec3(1.0));
    bool guarded = false;
    for (const Instruction& in : simplified.instructions) {
        guarded = guarded || (in.op == Op::Sqrt && in.guard != k_none);
    }
    EXPECT_TRUE(guarded) << dump(simplified);
    PointEvaluator original(tape);
    PointEvaluator points(simplified);
    test::HashStream hash(4);
    for (const glm::dvec3& q : test::box_samples({glm::dvec3(-1.0), glm::dvec3(1.0)}, 32, hash)) {
        EXPECT_EQ(inside(original, q), inside(points, q)) << q.x << " " << q.y << " " << q.z;
    }
}

TEST(TapeSimplify, TimePerBoxOnAUnionOf100Spheres) {
    const Tape tape = grid_union(nullptr);
    Bbox region;
    region.min = {-1.2, -1.2, -1.2};
    region.max = {1.2, 1.2, 1.2};
    std::vector<Box> boxes;
    test::HashStream hash(9);
    for (int k = 0; k < 2000; ++k) {
        const glm::dvec3 lo(-1.2 + 2.2 * hash.next(), -1.2 + 2.2 * hash.next(),
                            -1.2 + 2.2 * hash.next());
        boxes.push_back({lo, lo + 0.2});
    }
    IntervalEvaluator evaluator(tape);
    Simplifier simplifier(tape);
    double sum = 0.0;
    std::size_t kept = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const Box& box : boxes) {
        sum += evaluator.interval(box.lo, box.hi).hi;
    }
    const auto t1 = std::chrono::steady_clock::now();
    double sub_seconds = 0.0;
    for (const Box& box : boxes) {
        const Tape& simplified = simplifier.simplify(box.lo, box.hi);
        kept += simplified.instructions.size();
        // The simplified tape over the box's eight octants, as a tile's sub-boxes would be.
        IntervalEvaluator short_evaluator(simplified);
        const glm::dvec3 half = 0.5 * (box.hi - box.lo);
        const auto s0 = std::chrono::steady_clock::now();
        for (int k = 0; k < 8; ++k) {
            const glm::dvec3 lo = box.lo + glm::dvec3(k & 1, k >> 1 & 1, k >> 2 & 1) * half;
            sum += short_evaluator.interval(lo, lo + half).hi;
        }
        sub_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    }
    const auto t2 = std::chrono::steady_clock::now();
    const auto us = [&](auto d) {
        return std::chrono::duration<double, std::micro>(d).count() / boxes.size();
    };
    std::printf("100-sphere union (%zu instructions), boxes 0.2 wide: interval() %.2f us, "
                "simplify() %.2f us a box (%.2f us with 8 octants' intervals of the result), "
                "%.1f instructions kept on average; an octant's interval() on the result "
                "%.3f us\n",
                tape.instructions.size(), us(t1 - t0),
                us(t2 - t1) - 1e6 * sub_seconds / boxes.size(), us(t2 - t1),
                static_cast<double>(kept) / boxes.size(), 1e6 * sub_seconds / (8.0 * boxes.size()));
    EXPECT_FALSE(std::isnan(sum));
}

} // namespace
} // namespace hf::tape
