#include "hf2glsl/tape/point_evaluator.hpp"

#include <array>
#include <limits>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/builtin_ops.hpp"

namespace hf::tape {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

double call(const Builtin& builtin, double a, double b, const char*& error) {
    const std::array<ArgValue, 2> args{ArgValue{a, nullptr, 0}, ArgValue{b, nullptr, 0}};
    EvalStatus status;
    const double value =
        builtin.cpu(std::span<const ArgValue>(args.data(), builtin.params.size()), status);
    error = status.error;
    return value;
}

} // namespace

double apply(Op op, double constant, double a, double b, double c, const char*& error) {
    error = nullptr;
    EvalStatus status;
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
        return ops::truthy(a) ? 0.0 : 1.0;
    case Op::Square:
        return a * a;
    case Op::RoundHalfUp:
        return ops::round_half_up(a);
    case Op::Add:
        return a + b;
    case Op::Sub:
        return a - b;
    case Op::Mul:
        return a * b;
    case Op::Div: {
        const double value = ops::divide(a, b, status);
        error = status.error;
        return value;
    }
    case Op::Pow: {
        const double value = ops::power(a, b, status);
        error = status.error;
        return value;
    }
    case Op::Union:
        return ops::set_union(a, b);
    case Op::Intersection:
        return ops::set_intersection(a, b);
    case Op::Subtraction:
        return ops::set_subtraction(a, b);
    case Op::Less:
        return a < b ? 1.0 : 0.0;
    case Op::LessEqual:
        return a <= b ? 1.0 : 0.0;
    case Op::Equal:
        return ops::equal(a, b);
    case Op::NotEqual:
        return ops::not_equal(a, b);
    case Op::And:
        return ops::truthy(a) && ops::truthy(b) ? 1.0 : 0.0;
    case Op::Or:
        return ops::truthy(a) || ops::truthy(b) ? 1.0 : 0.0;
    case Op::Select:
        return ops::truthy(a) ? b : c;
    case Op::FailIf:
        if (ops::truthy(a)) {
            error = "a variable was read before it was assigned";
        }
        return 0.0;
    default:
        return call(*builtin_of(op), a, b, error);
    }
}

PointEvaluator::PointEvaluator(const Tape& tape)
    : tape_(tape), registers_(tape.instructions.size(), 0.0),
      attributes_(tape.attributes.size(), 0.0) {}

double PointEvaluator::value(const glm::dvec3& p) {
    last_error_ = nullptr;
    const auto reg = [&](std::uint32_t r) { return r == k_none ? 0.0 : registers_[r]; };
    for (std::size_t i = 0; i < tape_.instructions.size(); ++i) {
        const Instruction& in = tape_.instructions[i];
        double value = 0.0;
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
            value = apply(in.op, in.constant, reg(in.a), reg(in.b), reg(in.c), error);
            if (error != nullptr && last_error_ == nullptr &&
                (in.guard == k_none || ops::truthy(registers_[in.guard]))) {
                last_error_ = error;
            }
        }
        }
        registers_[i] = value;
    }
    for (std::size_t k = 0; k < attributes_.size(); ++k) {
        attributes_[k] = registers_[tape_.attributes[k]];
    }
    return last_error_ != nullptr ? k_nan : registers_[tape_.field];
}

} // namespace hf::tape
