#include "hf2glsl/tape/point_evaluator.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hf2glsl/runtime.hpp"

namespace hf::tape {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// The messages of the built-ins and operators whose errors the ops raise (library/math.cpp,
// runtime.cpp); tests/tape/tape_ops_test.cpp holds them to the built-ins' own.
constexpr const char* k_sqrt_error = "square root of a negative value";
constexpr const char* k_log_error = "logarithm of a value <= 0";
constexpr const char* k_tan_error = "tan of an argument where cos is 0";
constexpr const char* k_arc_error = "argument of asin/acos outside [-1, 1]";
constexpr const char* k_division_error = "division by zero";
constexpr const char* k_modulo_error = "modulo by zero";
constexpr const char* k_unassigned_error = "a variable was read before it was assigned";

inline bool truthy(double v) { return std::abs(v) >= k_eps; }

inline double round_half_up(double d) {
    const double c = std::ceil(d);
    return (c - d > 0.5) ? c - 1.0 : c;
}

inline double set_intersection(double f1, double f2) {
    const double sum = f1 + f2;
    const double root = std::sqrt(f1 * f1 + f2 * f2);
    return sum <= 0.0 ? sum - root : 2.0 * f1 * f2 / (sum + root);
}

// One operation, inline in the evaluator's loop. The expressions are copies of the built-ins'
// CPU functions (library/math.cpp) and of ops:: (runtime.cpp), so that the loop calls no
// function pointer; only Pow calls ops::power (rare, and a loop). Sets `error` (left as it is
// otherwise) where the operation's run-time error happens.
[[gnu::always_inline]] inline double compute(Op op, double constant, double a, double b, double c,
                                             const char*& error) {
    switch (op) {
    case Op::Constant:
        return constant;
    case Op::X:
    case Op::Y:
    case Op::Z:
        return k_nan; // read by the evaluator from the point
    case Op::Neg:
        return -a;
    case Op::Not:
        return truthy(a) ? 0.0 : 1.0;
    case Op::Square:
        return a * a;
    case Op::Sqrt:
        if (a < 0.0) {
            error = k_sqrt_error;
            return 0.0;
        }
        return std::sqrt(a);
    case Op::Exp:
        return std::exp(a);
    case Op::Log:
        if (!(a > 0.0)) {
            error = k_log_error;
            return 0.0;
        }
        return std::log(a);
    case Op::Logd:
        if (!(a > 0.0)) {
            error = k_log_error;
            return 0.0;
        }
        return std::log10(a);
    case Op::Sin:
        return std::sin(a);
    case Op::Cos:
        return std::cos(a);
    case Op::Tan:
        if (std::abs(std::cos(a)) < k_eps) {
            error = k_tan_error;
            return 0.0;
        }
        return std::tan(a);
    case Op::Asin:
        if (std::abs(a) > 1.0) {
            error = k_arc_error;
            return 0.0;
        }
        return std::asin(a);
    case Op::Acos:
        if (std::abs(a) > 1.0) {
            error = k_arc_error;
            return 0.0;
        }
        return std::acos(a);
    case Op::Atan:
        return std::atan(a);
    case Op::Abs:
        return std::abs(a);
    case Op::Sinh:
        return std::sinh(a);
    case Op::Cosh:
        return std::cosh(a);
    case Op::Tanh:
        return std::tanh(a);
    case Op::Sign:
        return a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0);
    case Op::Ceil:
        return std::ceil(a);
    case Op::Floor:
        return std::floor(a);
    case Op::Int:
        return std::trunc(a);
    case Op::Frac:
        return a - std::trunc(a);
    case Op::RoundHalfUp:
        return round_half_up(a);
    case Op::Add:
        return a + b;
    case Op::Sub:
        return a - b;
    case Op::Mul:
        return a * b;
    case Op::Div:
        if (std::abs(b) < k_eps) {
            error = k_division_error;
            return 0.0;
        }
        return a / b;
    case Op::Pow: {
        EvalStatus status;
        const double value = ops::power(a, b, status);
        if (status.failed()) {
            error = status.error;
        }
        return value;
    }
    case Op::Mod: {
        const double ra = round_half_up(a);
        const double rb = round_half_up(b);
        if (rb == 0.0) {
            error = k_modulo_error;
            return 0.0;
        }
        return std::fmod(ra, rb);
    }
    case Op::Atan2:
        if (b == 0.0 && a == 0.0) {
            return 0.0;
        }
        return std::atan2(a, b);
    case Op::Min:
        return a < b ? a : b;
    case Op::Max:
        return a > b ? a : b;
    case Op::Union: {
        const double sum = a + b;
        const double root = std::sqrt(a * a + b * b);
        return sum >= 0.0 ? sum + root : -2.0 * a * b / (root - sum);
    }
    case Op::Intersection:
        return set_intersection(a, b);
    case Op::Subtraction:
        return set_intersection(a, -b);
    case Op::Less:
        return a < b ? 1.0 : 0.0;
    case Op::LessEqual:
        return a <= b ? 1.0 : 0.0;
    case Op::Equal:
        return std::abs(a - b) < k_eps ? 1.0 : 0.0;
    case Op::NotEqual:
        return std::abs(a - b) >= k_eps ? 1.0 : 0.0;
    case Op::And:
        return truthy(a) && truthy(b) ? 1.0 : 0.0;
    case Op::Or:
        return truthy(a) || truthy(b) ? 1.0 : 0.0;
    case Op::Select:
        return truthy(a) ? b : c;
    case Op::FailIf:
        if (truthy(a)) {
            error = k_unassigned_error;
        }
        return 0.0;
    }
    return k_nan;
}

/// One instruction of PointEvaluator::values over its lanes: compute() of one operation, whose
/// switch the constant `op` folds away, so the lanes share one dispatch (the values are
/// compute()'s, bit for bit).
template <Op op>
[[gnu::always_inline]] inline void
run_lanes(double constant, std::span<const glm::dvec3> points, double* row, const double* a,
          const double* b, const double* c, const double* guard, std::span<bool> failed) {
    const std::size_t lanes = points.size();
    if constexpr (op == Op::X) {
        for (std::size_t l = 0; l < lanes; ++l) {
            row[l] = points[l].x;
        }
    } else if constexpr (op == Op::Y) {
        for (std::size_t l = 0; l < lanes; ++l) {
            row[l] = points[l].y;
        }
    } else if constexpr (op == Op::Z) {
        for (std::size_t l = 0; l < lanes; ++l) {
            row[l] = points[l].z;
        }
    } else {
        for (std::size_t l = 0; l < lanes; ++l) {
            const char* error = nullptr;
            row[l] = compute(op, constant, a[l], b[l], c[l], error);
            if (error != nullptr) [[unlikely]] {
                failed[l] = failed[l] || truthy(guard[l]);
            }
        }
    }
}

} // namespace

double apply(Op op, double constant, double a, double b, double c, const char*& error) {
    error = nullptr;
    return compute(op, constant, a, b, c, error);
}

// The instructions are copied with every missing operand pointing at a register that holds 0
// and every missing guard at one that holds 1, so the loop reads operands without a test.
PointEvaluator::PointEvaluator(const Tape& tape)
    : tape_(tape), code_(tape.instructions), registers_(tape.instructions.size() + 2, 0.0),
      attributes_(tape.attributes.size(), 0.0) {
    // The batch's rows of the 0 and 1 registers are set once, in values().
    const auto zero = static_cast<std::uint32_t>(code_.size());
    const std::uint32_t one = zero + 1;
    registers_[one] = 1.0;
    for (Instruction& in : code_) {
        in.a = in.a == k_none ? zero : in.a;
        in.b = in.b == k_none ? zero : in.b;
        in.c = in.c == k_none ? zero : in.c;
        in.guard = in.guard == k_none ? one : in.guard;
    }
}

double PointEvaluator::value(const glm::dvec3& p) {
    const char* failure = nullptr;
    double* const r = registers_.data();
    const Instruction* const code = code_.data();
    const std::size_t count = code_.size();
    for (std::size_t i = 0; i < count; ++i) {
        const Instruction& in = code[i];
        double value;
        switch (in.op) {
        case Op::X:
            value = p.x;
            break;
        case Op::Y:
            value = p.y;
            break;
        case Op::Z:
            value = p.z;
            break;
        default: {
            const char* error = nullptr;
            value = compute(in.op, in.constant, r[in.a], r[in.b], r[in.c], error);
            if (error != nullptr) [[unlikely]] {
                if (failure == nullptr && truthy(r[in.guard])) {
                    failure = error;
                }
            }
        }
        }
        r[i] = value;
    }
    last_error_ = failure;
    for (std::size_t k = 0; k < attributes_.size(); ++k) {
        attributes_[k] = r[tape_.attributes[k]];
    }
    return failure != nullptr ? k_nan : r[tape_.field];
}

void PointEvaluator::values(std::span<const glm::dvec3> points, std::span<double> out) {
    const std::size_t lanes = points.size();
    if (lanes > k_batch || out.size() < lanes) {
        throw std::invalid_argument("PointEvaluator::values takes at most k_batch points");
    }
    const std::size_t count = code_.size();
    if (batch_.empty()) {
        batch_.assign((count + 2) * k_batch, 0.0);
        for (std::size_t l = 0; l < k_batch; ++l) {
            batch_[(count + 1) * k_batch + l] = 1.0;
        }
    }
    std::array<bool, k_batch> failed{};
    double* const r = batch_.data();
    const Instruction* const code = code_.data();
    for (std::size_t i = 0; i < count; ++i) {
        const Instruction& in = code[i];
        double* const row = r + i * k_batch;
        const double* const a = r + in.a * k_batch;
        const double* const b = r + in.b * k_batch;
        const double* const c = r + in.c * k_batch;
        const double* const guard = r + in.guard * k_batch;
        switch (in.op) {
#define HF_TAPE_LANES(name, spelling, operands, fails)                                             \
    case Op::name:                                                                                 \
        run_lanes<Op::name>(in.constant, points, row, a, b, c, guard, failed);                     \
        break;
            HF_TAPE_OPS(HF_TAPE_LANES)
#undef HF_TAPE_LANES
        }
    }
    const double* const field = r + tape_.field * k_batch;
    for (std::size_t l = 0; l < lanes; ++l) {
        out[l] = failed[l] ? k_nan : field[l];
    }
}

} // namespace hf::tape
