#pragma once
// Library functions as tape instructions (docs/tape.md, "Library functions"): each expansion
// emits the operations of the function's CPU code (hf2glsl/library/*.cpp) in the same order, so
// that the tape's values are the tree evaluator's. Where the CPU code branches on an argument,
// the expansion branches at lowering when it is a constant, else it emits a Select.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hf2glsl/runtime.hpp"
#include "hf2glsl/tape/tape_builder.hpp"

namespace hf::tape {

/// One argument of a call: a real (`real`) or an array of registers (`array`, which the space
/// transformations and the attribute functions write into).
struct ExpandArg {
    Reg real = k_none;
    std::vector<Reg>* array = nullptr;
};

/// One call being expanded. An expansion that cannot express its arguments sets `reason`.
struct Call {
    TapeBuilder& tape;
    std::span<const ExpandArg> args;
    std::string reason;
};

/// Emits one library function; returns its value's register.
using Expansion = Reg (*)(Call& call);

/// One library function with a tape form.
struct ExpansionRow {
    std::string_view name; ///< lower-case, as Builtin::name
    Expansion expand;
};

/// The expansion of the built-in `name` (lower-case), or nullptr when it has no tape form.
Expansion find_expansion(std::string_view name);

std::span<const ExpansionRow> primitive_expansions();
std::span<const ExpansionRow> transformation_expansions();
std::span<const ExpansionRow> blend_expansions();
std::span<const ExpansionRow> convolution_expansions();
std::span<const ExpansionRow> attribute_expansions();
std::span<const ExpansionRow> distance_expansions();
std::span<const ExpansionRow> attribute_pattern_expansions();

/// A register with the arithmetic of the CPU code, for writing expansions line for line as the
/// CPU functions they mirror.
struct V {
    TapeBuilder* t;
    Reg r;

    V op(Op o, V b) const { return {t, t->emit(o, r, b.r)}; }
    V op(Op o) const { return {t, t->emit(o, r)}; }
    V k(double v) const { return {t, t->constant(v)}; }
    bool constant() const { return t->is_constant(r); }
    double value() const { return t->value(r); }
};

inline V operator+(V a, V b) { return a.op(Op::Add, b); }
inline V operator-(V a, V b) { return a.op(Op::Sub, b); }
inline V operator*(V a, V b) { return a.op(Op::Mul, b); }
inline V operator-(V a) { return a.op(Op::Neg); }
inline V operator+(V a, double b) { return a + a.k(b); }
inline V operator-(V a, double b) { return a - a.k(b); }
inline V operator*(V a, double b) { return a * a.k(b); }
inline V operator+(double a, V b) { return b.k(a) + b; }
inline V operator-(double a, V b) { return b.k(a) - b; }
inline V operator*(double a, V b) { return b.k(a) * b; }

/// ops::divide: fails (guarded) for |b| < EPS.
inline V divide(V a, V b) { return a.op(Op::Div, b); }
/// The plain C++ a / b where the CPU code knows |b| >= EPS (its value is then a / b).
inline V plain_divide(V a, V b) { return {a.t, a.t->emit_unchecked(Op::Div, a.r, b.r)}; }
inline V plain_divide(V a, double b) { return plain_divide(a, a.k(b)); }
inline V plain_divide(double a, V b) { return plain_divide(b.k(a), b); }
/// std::sqrt of a value that is never negative (a sum of squares).
inline V sqrt_nonnegative(V a) { return {a.t, a.t->emit_unchecked(Op::Sqrt, a.r)}; }
inline V square(V a) { return a.op(Op::Square); }
inline V exp(V a) { return a.op(Op::Exp); }
inline V sin(V a) { return a.op(Op::Sin); }
inline V cos(V a) { return a.op(Op::Cos); }
inline V abs(V a) { return a.op(Op::Abs); }
inline V atan(V a) { return a.op(Op::Atan); }
inline V logical_not(V a) { return a.op(Op::Not); }
inline V less(V a, V b) { return a.op(Op::Less, b); }
inline V less_equal(V a, V b) { return a.op(Op::LessEqual, b); }
inline V logical_or(V a, V b) { return a.op(Op::Or, b); }
inline V set_intersection(V a, V b) { return a.op(Op::Intersection, b); }
inline V set_union(V a, V b) { return a.op(Op::Union, b); }
/// cond ? a : b (cond a 1/0 register).
inline V select(V cond, V a, V b) { return {a.t, a.t->emit(Op::Select, cond.r, a.r, b.r)}; }
inline V logical_and(V a, V b) { return a.op(Op::And, b); }
/// |a| < EPS (1 or 0).
inline V tiny(V a) { return less(abs(a), a.k(k_eps)); }
/// `formula`, or the sentinel where `degenerate` holds (folded when it is a constant).
inline V unless_degenerate(V degenerate, V formula) {
    return select(degenerate, formula.k(k_sentinel), formula);
}
/// The plain C++ a / b for any b: where |b| < EPS (the tape's division gives 0 there) the same
/// quotient of both scaled by 2^60, which is exact. Differs from C only for |b| < 2^-60 EPS
/// (about 8.7e-25; C gives a huge quotient or inf, the tape 0) and where a 2^60 overflows.
inline V exact_divide(V a, V b) {
    constexpr double k_scale = 0x1p60;
    return select(tiny(b), plain_divide(a * k_scale, b * k_scale), plain_divide(a, b));
}
/// glm::dot(d, d) of a 3-vector: (x x + y y) + z z.
inline V dot3(V x, V y, V z) {
    // One statement each: the order of the instructions (not their values) would otherwise be
    // the compiler's order of evaluating operands.
    const V xx = square(x);
    const V yy = square(y);
    const V zz = square(z);
    return xx + yy + zz;
}

/// Argument `k` of the call as a value.
inline V real(const Call& call, std::size_t k) { return {&call.tape, call.args[k].real}; }
/// Element `i` of array argument `k`.
inline V element(const Call& call, std::size_t k, std::size_t i) {
    return {&call.tape, (*call.args[k].array)[i]};
}
/// Element `i` of array argument `k`, 0 outside it (attributes.cpp's `at`).
inline V at(const Call& call, std::size_t k, std::size_t i) {
    const std::vector<Reg>& array = *call.args[k].array;
    return {&call.tape, i < array.size() ? array[i] : call.tape.constant(0.0)};
}
/// Three registers: a point or a vector.
struct V3 {
    V x, y, z;
};

inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

/// A vector as the coordinate along axis `Axis` (0, 1, 2: x, y, z) and the two others in
/// order: (x, y, z), (y, x, z), (z, x, y), as the library's cones and tori take them.
struct AlongAxis {
    V axial, u, v;
};
template <int Axis> AlongAxis along_axis(V3 d) {
    return Axis == 0 ? AlongAxis{d.x, d.y, d.z}
                     : (Axis == 1 ? AlongAxis{d.y, d.x, d.z} : AlongAxis{d.z, d.x, d.y});
}

/// Elements 1..3 of array argument `k`.
inline V3 point(const Call& call, std::size_t k) {
    return {element(call, k, 0), element(call, k, 1), element(call, k, 2)};
}

/// Writes elements 1..3 of array argument `k`.
inline void store_point(const Call& call, std::size_t k, V x, V y, V z) {
    std::vector<Reg>& array = *call.args[k].array;
    array[0] = x.r;
    array[1] = y.r;
    array[2] = z.r;
}

} // namespace hf::tape
