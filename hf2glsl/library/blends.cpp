// LIBRARY.md section 5: Pasko/Savchenko displacement blends. Twins: glsl/library/blend_uni.glsl,
// blend_int.glsl; the shared bump is glsl/library/blend_bump.glsl.

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"

namespace hf {
namespace {

using library::Args;
using library::k_real;

/// a0 / (1 + (f1/a1)^2 + (f2/a2)^2), the displacement added to the set operation.
double blend_bump(double f1, double f2, double a0, double a1, double a2, EvalStatus& status) {
    const double s1 = ops::divide(f1, a1, status);
    const double s2 = ops::divide(f2, a2, status);
    return a0 / (1.0 + s1 * s1 + s2 * s2);
}

double eval_blend_uni(Args args, EvalStatus& status) {
    const double f1 = args[0].real;
    const double f2 = args[1].real;
    return ops::set_union(f1, f2) +
           blend_bump(f1, f2, args[2].real, args[3].real, args[4].real, status);
}

double eval_blend_int(Args args, EvalStatus& status) {
    const double f1 = args[0].real;
    const double f2 = args[1].real;
    return ops::set_intersection(f1, f2) +
           blend_bump(f1, f2, args[2].real, args[3].real, args[4].real, status);
}

// Interval forms (docs/interval.md): the union and intersection bounds (monotone) plus the
// bump's (natural interval extension). Twins: glsl/library/iv_blend_uni.glsl, iv_blend_int.glsl,
// iv_blend_bump.glsl.

using library::IntervalArgs;

Interval iv_blend_bump(Interval f1, Interval f2, Interval a0, Interval a1, Interval a2,
                       IntervalStatus& status) {
    const Interval s1 = iv::divide(f1, a1, status);
    const Interval s2 = iv::divide(f2, a2, status);
    const Interval denominator = iv::add(iv::add(iv::point(1.0), iv::square(s1)), iv::square(s2));
    // denominator >= 1: the plain division of the point form never fails.
    return iv::divide(a0, denominator, status);
}

Interval iv_blend_uni(IntervalArgs args, IntervalStatus& status) {
    const Interval f1 = args[0].real;
    const Interval f2 = args[1].real;
    return iv::add(iv::set_union(f1, f2), iv_blend_bump(f1, f2, args[2].real, args[3].real,
                                                        args[4].real, status));
}

Interval iv_blend_int(IntervalArgs args, IntervalStatus& status) {
    const Interval f1 = args[0].real;
    const Interval f2 = args[1].real;
    return iv::add(iv::set_intersection(f1, f2), iv_blend_bump(f1, f2, args[2].real, args[3].real,
                                                               args[4].real, status));
}

constexpr ParamSpec k_five[] = {k_real, k_real, k_real, k_real, k_real};

constexpr BuiltinGroup k_group = BuiltinGroup::Blend;

constexpr Builtin k_rows[] = {
    {"hfblenduni", "hfBlendUni", k_group, k_five, eval_blend_uni, "hf_blenduni", "blend_uni.glsl",
     "blend_bump.glsl", iv_blend_uni, "iv_blend_uni.glsl", "iv_blend_bump.glsl"},
    {"hfblendint", "hfBlendInt", k_group, k_five, eval_blend_int, "hf_blendint", "blend_int.glsl",
     "blend_bump.glsl", iv_blend_int, "iv_blend_int.glsl", "iv_blend_bump.glsl"},
};

} // namespace

std::span<const Builtin> blend_builtins() { return k_rows; }

} // namespace hf
