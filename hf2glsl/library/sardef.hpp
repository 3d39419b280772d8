#pragma once
// The SARDEF set operations (Fayolle 2004; the reference's sardf.c: uni_sardef_1, int_sardef_1)
// and the stripe blends they share with hfDBlendUni and hfDBlendInt, at points and over
// intervals (LIBRARY.md section 6). GLSL twins: glsl/library/sardef.glsl (points) and
// iv_sardef.glsl (intervals).

#include "hf2glsl/interval.hpp"

namespace hf::library {

/// |v| below this counts as zero in the SARDEF operations (sardf.c).
inline constexpr double k_sardef_zero = 1e-7;

/// 1/t with IEEE semantics at t = 0 (an infinity with the sign of t), as the reference's
/// 1/tan(alpha) is for alpha = 0.
double sardef_reciprocal(double t);

/// uni_sardef_1(x, y, r, alpha): unbounded blend of angle alpha where both are positive, bounded
/// blend of radius r where both are negative, max elsewhere.
double sardef_union(double x, double y, double r, double alpha);
/// int_sardef_1(x, y, r, alpha): bounded blend of radius r where both are positive, unbounded
/// blend of angle alpha where both are negative, min elsewhere.
double sardef_intersection(double x, double y, double r, double alpha);
/// The fixed-radius union blend of hfDBlendUni's stripe; 0 when there is no root.
double stripe_union(double x, double y, double r);
/// The fixed-radius intersection blend of hfDBlendInt's stripe; 0 when there is no root.
double stripe_intersection(double x, double y, double r);
/// hfDBlendUni(x, y, r): the stripe |y - x| <= r blends, max outside it. Outside, both tests
/// run in turn (they can both hold when r < 0; the second wins; neither: 0), as in the reference.
double blend_union(double x, double y, double r);
/// hfDBlendInt(x, y, r): the stripe |y - x| <= r blends, min outside it; outside as blend_union.
double blend_intersection(double x, double y, double r);

/// sardef_union over the box x times y (r and alpha single numbers): the hull of every branch
/// of the point form that a point of the box can take, each bounded over the box.
Interval iv_sardef_union(Interval x, Interval y, double r, double alpha, IntervalStatus& status);
/// sardef_intersection over the box x times y, as iv_sardef_union.
Interval iv_sardef_intersection(Interval x, Interval y, double r, double alpha,
                                IntervalStatus& status);
/// hfDBlendUni(x, y, r) over the box x times y (r a single number).
Interval iv_blend_union(Interval x, Interval y, double r, IntervalStatus& status);
/// hfDBlendInt(x, y, r) over the box x times y (r a single number).
Interval iv_blend_intersection(Interval x, Interval y, double r, IntervalStatus& status);

} // namespace hf::library
