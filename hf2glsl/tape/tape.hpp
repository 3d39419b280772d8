#pragma once
// The model as a flat tape (docs/tape.md): the checked program lowered to a list of primitive
// operations in SSA form, which every evaluator reads (points and boxes on the CPU, the
// interpreter shader on the GPU) and which a box's interval evaluation can shorten (per-tile
// pruning). Instruction i defines register i.

#include <cstdint>
#include <string>
#include <vector>

namespace hf {
struct Builtin;
}

namespace hf::tape {

/// No register (an instruction without a guard, an unused operand).
inline constexpr std::uint32_t k_none = 0xFFFFFFFFu;

// What each operation computes, where the name does not say it:
//   Constant: `constant`
//   X: the point's x
//   Y: the point's y
//   Z: the point's z
//   Neg: -a
//   Not: 1 where a is false (|a| < EPS), else 0
//   Square: a * a (the interval form knows both factors are one value)
//   Sqrt: fails for a < 0
//   Log: fails for a <= 0
//   Logd: the built-in logd; fails for a <= 0
//   Tan: fails where cos a is 0
//   Asin: fails outside [-1, 1]
//   Acos: fails outside [-1, 1]
//   Sign: -1, 0 or 1
//   Int: truncation towards 0
//   Frac: a - int(a)
//   RoundHalfUp: the reference's HF_round
//   Div: fails for |b| < EPS
//   Pow: a ^ b by ops::power; fails as it does
//   Mod: the built-in mod; fails for a zero divisor
//   Atan2: the built-in atan2(a, b): a is y
//   Union: R-function a | b
//   Intersection: R-function a & b (also @)
//   Subtraction: R-function a \ b
//   Less: 1 or 0
//   LessEqual: 1 or 0
//   Equal: ops::equal (EPS)
//   NotEqual: ops::not_equal
//   And: 1 where both are true, else 0
//   Or: 1 where either is true, else 0
//   Select: b where a is true, else c (a point-dependent if)
//   FailIf: fails where a is true; value 0
/// The operations, one row each: name, spelling in dumps, operand count (a, b, c), whether a
/// run-time error of it fails the evaluation (the reference's rules: hf2glsl/runtime.hpp and the
/// section 1 built-ins of library/math.cpp; only where the instruction's guard is true), and
/// what it computes. "True" is |v| >= EPS (ops::truthy).
#define HF_TAPE_OPS(OP)                                                                            \
    OP(Constant, "const", 0, false)                                                                \
    OP(X, "x", 0, false)                                                                           \
    OP(Y, "y", 0, false)                                                                           \
    OP(Z, "z", 0, false)                                                                           \
    OP(Neg, "neg", 1, false)                                                                       \
    OP(Not, "not", 1, false)                                                                       \
    OP(Square, "square", 1, false)                                                                 \
    OP(Sqrt, "sqrt", 1, true)                                                                      \
    OP(Exp, "exp", 1, false)                                                                       \
    OP(Log, "log", 1, true)                                                                        \
    OP(Logd, "logd", 1, true)                                                                      \
    OP(Sin, "sin", 1, false)                                                                       \
    OP(Cos, "cos", 1, false)                                                                       \
    OP(Tan, "tan", 1, true)                                                                        \
    OP(Asin, "asin", 1, true)                                                                      \
    OP(Acos, "acos", 1, true)                                                                      \
    OP(Atan, "atan", 1, false)                                                                     \
    OP(Abs, "abs", 1, false)                                                                       \
    OP(Sinh, "sinh", 1, false)                                                                     \
    OP(Cosh, "cosh", 1, false)                                                                     \
    OP(Tanh, "tanh", 1, false)                                                                     \
    OP(Sign, "sign", 1, false)                                                                     \
    OP(Ceil, "ceil", 1, false)                                                                     \
    OP(Floor, "floor", 1, false)                                                                   \
    OP(Int, "int", 1, false)                                                                       \
    OP(Frac, "frac", 1, false)                                                                     \
    OP(RoundHalfUp, "round", 1, false)                                                             \
    OP(Add, "add", 2, false)                                                                       \
    OP(Sub, "sub", 2, false)                                                                       \
    OP(Mul, "mul", 2, false)                                                                       \
    OP(Div, "div", 2, true)                                                                        \
    OP(Pow, "pow", 2, true)                                                                        \
    OP(Mod, "mod", 2, true)                                                                        \
    OP(Atan2, "atan2", 2, false)                                                                   \
    OP(Min, "min", 2, false)                                                                       \
    OP(Max, "max", 2, false)                                                                       \
    OP(Union, "union", 2, false)                                                                   \
    OP(Intersection, "intersection", 2, false)                                                     \
    OP(Subtraction, "subtraction", 2, false)                                                       \
    OP(Less, "less", 2, false)                                                                     \
    OP(LessEqual, "less_equal", 2, false)                                                          \
    OP(Equal, "equal", 2, false)                                                                   \
    OP(NotEqual, "not_equal", 2, false)                                                            \
    OP(And, "and", 2, false)                                                                       \
    OP(Or, "or", 2, false)                                                                         \
    OP(Select, "select", 3, false)                                                                 \
    OP(FailIf, "fail_if", 1, true)

enum class Op : std::uint8_t {
#define HF_TAPE_ENUM(name, spelling, operands, fails) name,
    HF_TAPE_OPS(HF_TAPE_ENUM)
#undef HF_TAPE_ENUM
};

/// One operation. Its value is register (its index in Tape::instructions).
struct Instruction {
    Op op = Op::Constant;
    std::uint32_t a = k_none;
    std::uint32_t b = k_none;
    std::uint32_t c = k_none;
    /// The instruction's run-time error counts only where this register is true (the path
    /// condition of the branches it sits in); k_none: always.
    std::uint32_t guard = k_none;
    /// Op::Constant's value.
    double constant = 0.0;
};

/// One argument value of an IntervalHint: a register, or (`reg` k_none) a constant.
struct HintOperand {
    std::uint32_t reg = k_none;
    double constant = 0.0;
    bool operator==(const HintOperand&) const = default;
};

/// A library call the lowering expanded into operations (docs/tape.md "Interval hints"): its
/// value is register `result`, exactly the built-in's CPU value of the operands, so the interval
/// evaluator intersects the result's bounds with the built-in's own interval form. Only the
/// interval evaluator reads hints (the point evaluators and the GPU ignore them).
struct IntervalHint {
    std::uint32_t result = k_none;
    const Builtin* builtin = nullptr;
    /// The arguments in call order; an array argument's elements one after another.
    std::vector<HintOperand> operands;
    /// Operands of each parameter: 1 for a real, the array's length for an array.
    std::vector<std::uint32_t> lengths;
    bool operator==(const IntervalHint&) const = default;
};

/// A lowered program: the field and the attributes as registers of one instruction list.
struct Tape {
    std::vector<Instruction> instructions;
    /// The field's register.
    std::uint32_t field = k_none;
    /// s[1], s[2], ... of the main object (empty when its header has no s).
    std::vector<std::uint32_t> attributes;
    /// Interval hints, sorted by result register (several may share one).
    std::vector<IntervalHint> hints;
};

/// Number of operands (0 to 3) an operation reads.
int operand_count(Op op);
/// True for the operations whose run-time errors fail the evaluation.
bool can_fail(Op op);
/// Lower-case name ("union"), for dumps and messages.
const char* op_name(Op op);

/// The tape as text, one instruction a line ("r12 = union r10 r11"), then "field r12", the s
/// registers ("s[1] r20") and the interval hints ("hint r9 = hfSphere([r0 r1 r2], [0 0 0], 5)":
/// the result register and the built-in's arguments, an array's in brackets), for `hf2glsl
/// --dump-tape` and test messages.
std::string dump(const Tape& tape);

} // namespace hf::tape
