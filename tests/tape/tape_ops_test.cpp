// Every tape operation against the function it stands for (the built-in's CPU function or the
// ops:: operator) on a table of arguments with the error cases: the same value bit for bit and
// the same error message. The point evaluator's loop inlines copies of their expressions.

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/builtins.hpp"
#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/point_evaluator.hpp"
#include "tests/tape/tape_compare.hpp"

namespace hf {
namespace {

using tape::Op;

constexpr double k_inf = std::numeric_limits<double>::infinity();

const std::vector<double> k_arguments = {0.0,
                                         -0.0,
                                         1.0,
                                         -1.0,
                                         0.5,
                                         -0.5,
                                         2.5,
                                         -2.5,
                                         1.5,
                                         -3.5,
                                         3.0,
                                         7.25,
                                         1e-7,
                                         -1e-7,
                                         1e-6,
                                         -1e-6,
                                         1.0000001,
                                         -1.0000001,
                                         1e300,
                                         -1e300,
                                         k_inf,
                                         -k_inf,
                                         std::numeric_limits<double>::quiet_NaN(),
                                         1.5707963267948966,
                                         0.49999999999999994};

// What the operation stands for, with the error the reference would raise.
struct Expected {
    double value;
    const char* error;
};

Expected builtin_value(const char* name, double a, double b) {
    const Builtin* builtin = find_builtin(name);
    const ArgValue args[2] = {{a, nullptr, 0}, {b, nullptr, 0}};
    EvalStatus status;
    const double value =
        builtin->cpu(std::span<const ArgValue>(args, builtin->params.size()), status);
    return {value, status.error};
}

Expected operator_value(Op op, double a, double b, double c) {
    EvalStatus status;
    switch (op) {
    case Op::Neg:
        return {-a, nullptr};
    case Op::Not:
        return {ops::truthy(a) ? 0.0 : 1.0, nullptr};
    case Op::Square:
        return {a * a, nullptr};
    case Op::RoundHalfUp:
        return {ops::round_half_up(a), nullptr};
    case Op::Add:
        return {a + b, nullptr};
    case Op::Sub:
        return {a - b, nullptr};
    case Op::Mul:
        return {a * b, nullptr};
    case Op::Div: {
        const double value = ops::divide(a, b, status);
        return {value, status.error};
    }
    case Op::Pow: {
        const double value = ops::power(a, b, status);
        return {value, status.error};
    }
    case Op::Union:
        return {ops::set_union(a, b), nullptr};
    case Op::Intersection:
        return {ops::set_intersection(a, b), nullptr};
    case Op::Subtraction:
        return {ops::set_subtraction(a, b), nullptr};
    case Op::Less:
        return {a < b ? 1.0 : 0.0, nullptr};
    case Op::LessEqual:
        return {a <= b ? 1.0 : 0.0, nullptr};
    case Op::Equal:
        return {ops::equal(a, b), nullptr};
    case Op::NotEqual:
        return {ops::not_equal(a, b), nullptr};
    case Op::And:
        return {ops::truthy(a) && ops::truthy(b) ? 1.0 : 0.0, nullptr};
    case Op::Or:
        return {ops::truthy(a) || ops::truthy(b) ? 1.0 : 0.0, nullptr};
    case Op::Select:
        return {ops::truthy(a) ? b : c, nullptr};
    case Op::FailIf:
        return {0.0, ops::truthy(a) ? "a variable was read before it was assigned" : nullptr};
    default:
        ADD_FAILURE() << tape::op_name(op) << " has no expected value";
        return {0.0, nullptr};
    }
}

// The section 1 operations: the built-in each is.
const char* builtin_name(Op op) {
    switch (op) {
    case Op::Sqrt:
        return "sqrt";
    case Op::Exp:
        return "exp";
    case Op::Log:
        return "log";
    case Op::Logd:
        return "logd";
    case Op::Sin:
        return "sin";
    case Op::Cos:
        return "cos";
    case Op::Tan:
        return "tan";
    case Op::Asin:
        return "asin";
    case Op::Acos:
        return "acos";
    case Op::Atan:
        return "atan";
    case Op::Abs:
        return "abs";
    case Op::Sinh:
        return "sinh";
    case Op::Cosh:
        return "cosh";
    case Op::Tanh:
        return "tanh";
    case Op::Sign:
        return "sign";
    case Op::Ceil:
        return "ceil";
    case Op::Floor:
        return "floor";
    case Op::Int:
        return "int";
    case Op::Frac:
        return "frac";
    case Op::Mod:
        return "mod";
    case Op::Atan2:
        return "atan2";
    case Op::Min:
        return "min";
    case Op::Max:
        return "max";
    default:
        return nullptr;
    }
}

std::string text(const char* error) { return error == nullptr ? "(none)" : error; }

// Every operation of the table but those the evaluator reads from the instruction or the point.
std::vector<Op> computed_ops() {
    std::vector<Op> ops;
#define HF_TAPE_OP_ENTRY(name, spelling, operands, fails) ops.push_back(Op::name);
    HF_TAPE_OPS(HF_TAPE_OP_ENTRY)
#undef HF_TAPE_OP_ENTRY
    std::erase_if(
        ops, [](Op op) { return op == Op::Constant || op == Op::X || op == Op::Y || op == Op::Z; });
    return ops;
}

TEST(TapeOps, EveryOpIsTheFunctionItStandsFor) {
    int checked = 0;
    for (const Op op : computed_ops()) {
        const int operands = tape::operand_count(op);
        const std::vector<double> none = {0.0};
        for (double a : k_arguments) {
            for (double b : operands >= 2 ? k_arguments : none) {
                for (double c : operands >= 3 ? k_arguments : none) {
                    const char* error = nullptr;
                    const double value = tape::apply(op, 0.0, a, b, c, error);
                    const char* name = builtin_name(op);
                    const Expected expected =
                        name != nullptr ? builtin_value(name, a, b) : operator_value(op, a, b, c);
                    ASSERT_TRUE(test::bit_equal(value, expected.value))
                        << tape::op_name(op) << "(" << a << ", " << b << ", " << c << "): " << value
                        << ", expected " << expected.value;
                    ASSERT_EQ(text(error), text(expected.error))
                        << tape::op_name(op) << "(" << a << ", " << b << ", " << c << ")";
                    ++checked;
                }
            }
        }
    }
    EXPECT_GT(checked, 10000);
}

TEST(TapeOps, CanFailIsWhereAnErrorHappens) {
    for (const Op op : computed_ops()) {
        bool failed = false;
        for (double a : k_arguments) {
            for (double b : k_arguments) {
                const char* error = nullptr;
                tape::apply(op, 0.0, a, b, 0.0, error);
                failed = failed || error != nullptr;
            }
        }
        EXPECT_EQ(failed, tape::can_fail(op)) << tape::op_name(op);
    }
}

} // namespace
} // namespace hf
