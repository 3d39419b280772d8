#include "hf2glsl/tape/gradient_evaluator.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"

namespace hf::tape {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

using glm::dvec3;

// d/d(x, y, z) of one operation with value `v` on (a, b, c), whose derivatives are da, db, dc.
// The values come from `apply`, so they are the point evaluator's.
dvec3 derivative(Op op, double v, double a, double b, double c, dvec3 da, dvec3 db, dvec3 dc) {
    const dvec3 zero(0.0);
    switch (op) {
    case Op::Neg:
        return -da;
    case Op::Square:
        return 2.0 * a * da;
    case Op::Sqrt:
        return v > 0.0 ? da * (0.5 / v) : zero;
    case Op::Exp:
        return v * da;
    case Op::Log:
        return a > 0.0 ? da / a : zero;
    case Op::Logd:
        return a > 0.0 ? da / (a * std::numbers::ln10) : zero;
    case Op::Sin:
        return std::cos(a) * da;
    case Op::Cos:
        return -std::sin(a) * da;
    case Op::Tan: {
        const double cos_a = std::cos(a);
        return da / (cos_a * cos_a);
    }
    case Op::Asin:
    case Op::Acos: {
        const double rest = 1.0 - a * a;
        const dvec3 d = rest > 0.0 ? da / std::sqrt(rest) : zero;
        return op == Op::Asin ? d : -d;
    }
    case Op::Atan:
        return da / (1.0 + a * a);
    case Op::Abs:
        return a < 0.0 ? -da : da;
    case Op::Sinh:
        return std::cosh(a) * da;
    case Op::Cosh:
        return std::sinh(a) * da;
    case Op::Tanh:
        return (1.0 - v * v) * da;
    case Op::Frac:
        return da;
    case Op::Add:
        return da + db;
    case Op::Sub:
        return da - db;
    case Op::Mul:
        return b * da + a * db;
    case Op::Div:
        return std::abs(b) < k_eps ? zero : (da * b - a * db) / (b * b);
    case Op::Pow: {
        // a^b: b a^(b-1) da, plus a^b log(a) db where a > 0 (a whole power of a <= 0 has no
        // derivative along b).
        const dvec3 along_a = std::abs(a) < k_eps ? zero : (b * v / a) * da;
        return a > 0.0 ? along_a + (v * std::log(a)) * db : along_a;
    }
    case Op::Atan2: {
        const double r2 = a * a + b * b;
        return r2 > 0.0 ? (b * da - a * db) / r2 : zero;
    }
    case Op::Min:
        return a < b ? da : db;
    case Op::Max:
        return a > b ? da : db;
    case Op::Union:
    case Op::Intersection:
    case Op::Subtraction: {
        // f1 + f2 +- sqrt(f1^2 + f2^2), whichever form ops:: computes it in.
        const double f2 = op == Op::Subtraction ? -b : b;
        const dvec3 d2 = op == Op::Subtraction ? -db : db;
        const double root = std::sqrt(a * a + f2 * f2);
        const dvec3 root_d = root > 0.0 ? (a * da + f2 * d2) / root : zero;
        return op == Op::Union ? da + d2 + root_d : da + d2 - root_d;
    }
    case Op::Select:
        return ops::truthy(a) ? db : dc;
    default:
        // Constants, the coordinates (set by the evaluator), the piecewise constant ops
        // (sign, ceil, floor, int, round, mod), comparisons, logic and fail_if.
        (void)c;
        return zero;
    }
}

} // namespace

GradientEvaluator::GradientEvaluator(const Tape& tape)
    : tape_(tape), values_(tape.instructions.size(), 0.0),
      derivatives_(tape.instructions.size(), dvec3(0.0)) {}

ValueGradient GradientEvaluator::evaluate(const glm::dvec3& p) {
    bool failed = false;
    const auto value_of = [&](std::uint32_t r) { return r == k_none ? 0.0 : values_[r]; };
    const auto derivative_of = [&](std::uint32_t r) {
        return r == k_none ? dvec3(0.0) : derivatives_[r];
    };
    for (std::size_t i = 0; i < tape_.instructions.size(); ++i) {
        const Instruction& in = tape_.instructions[i];
        switch (in.op) {
        case Op::X:
            values_[i] = p.x;
            derivatives_[i] = {1.0, 0.0, 0.0};
            continue;
        case Op::Y:
            values_[i] = p.y;
            derivatives_[i] = {0.0, 1.0, 0.0};
            continue;
        case Op::Z:
            values_[i] = p.z;
            derivatives_[i] = {0.0, 0.0, 1.0};
            continue;
        default:
            break;
        }
        const double a = value_of(in.a);
        const double b = value_of(in.b);
        const double c = value_of(in.c);
        const char* error = nullptr;
        const double v = apply(in.op, in.constant, a, b, c, error);
        if (error != nullptr && (in.guard == k_none || ops::truthy(values_[in.guard]))) {
            failed = true;
        }
        values_[i] = v;
        derivatives_[i] = derivative(in.op, v, a, b, c, derivative_of(in.a), derivative_of(in.b),
                                     derivative_of(in.c));
    }
    if (failed) {
        return {k_nan, dvec3(k_nan)};
    }
    return {values_[tape_.field], derivatives_[tape_.field]};
}

} // namespace hf::tape
