// The SARDEF operations and stripe blends over intervals (docs/interval.md, "Branching library
// functions"): the hull of every branch of the point form (sardef.glsl) that a point of the box
// can take, each bounded over the box. Twin: hf2glsl/library/sardef_interval.cpp, where the
// rationale is written down.

// The hull of no branch yet (hf_iv_hull with it gives the other operand).
const vec2 HF_IV_NO_BRANCH = vec2(HF_FLT_MAX, -HF_FLT_MAX);

// The hull of the branches taken; unknown when none was (only NaN gets there).
vec2 hf_iv_branches(vec2 hull) {
    return hull.x <= hull.y ? hull : hf_interval_unknown();
}

// Whether a < b, a <= b for some point of the box.
bool hf_iv_may_less(vec2 a, vec2 b) {
    return a.x < b.y;
}

bool hf_iv_may_less_equal(vec2 a, vec2 b) {
    return a.x <= b.y;
}

// A constant of the point form, widened: the interval and point forms compute it apart.
vec2 hf_iv_constant(float v) {
    return hf_iv_widen(vec2(v));
}

// The part of `a` above `v`, below `v`.
vec2 hf_iv_above(vec2 a, float v) {
    return vec2(max(a.x, v), a.y);
}

vec2 hf_iv_below(vec2 a, float v) {
    return vec2(a.x, min(a.y, v));
}

// a / b for b of one sign (b.x > 0 or b.y < 0); unknown otherwise.
vec2 hf_iv_quotient(vec2 a, vec2 b) {
    if (!(b.x > 0.0 || b.y < 0.0)) {
        return hf_interval_unknown();
    }
    return hf_iv_divide_one_sign(a, b);
}

// sqrt(max(v, 0)), never below 0 (the widening of hf_iv_sqrt can take its lower bound there).
vec2 hf_iv_clamped_sqrt(vec2 v) {
    return hf_iv_max(hf_iv_sqrt(hf_iv_max(v, vec2(0.0))), vec2(0.0));
}

// hf_sardef_lower_root(a, b, c) over intervals; where -b + root may reach 0 and a c < 0, the
// first form is bounded by sqrt(c / -a) in size (root >= sqrt(-4ac)), with the sign of c.
vec2 hf_iv_sardef_lower_root(vec2 a, vec2 b, vec2 c) {
    vec2 root =
        hf_iv_clamped_sqrt(hf_iv_sub(hf_iv_square(b), hf_iv_mul(hf_iv_mul(vec2(4.0), a), c)));
    vec2 hull = HF_IV_NO_BRANCH;
    if (b.x <= 0.0) {
        vec2 denominator = hf_iv_add(hf_iv_neg(hf_iv_below(b, 0.0)), root);
        if (denominator.x > 0.0) {
            hull = hf_iv_hull(hull, hf_iv_quotient(hf_iv_mul(vec2(2.0), c), denominator));
        } else if (a.y < 0.0 && c.x >= 0.0) {
            hull = hf_iv_hull(hull, hf_iv_widen(vec2(0.0, sqrt(c.y / -a.y))));
        } else if (a.x > 0.0 && c.y <= 0.0) {
            hull = hf_iv_hull(hull, hf_iv_widen(vec2(-sqrt(-c.x / a.x), 0.0)));
        } else {
            hull = hf_iv_hull(hull, hf_interval_unknown());
        }
    }
    if (b.y > 0.0) {
        hull = hf_iv_hull(hull, hf_iv_quotient(hf_iv_sub(hf_iv_neg(hf_iv_above(b, 0.0)), root),
                                               hf_iv_mul(vec2(2.0), a)));
    }
    return hf_iv_branches(hull);
}

// hf_sardef_corner_blend(x, y, r) for x, y > 0: m stays between its bisection's first bounds.
vec2 hf_iv_sardef_corner_blend(vec2 x, vec2 y, float r) {
    vec2 from = hf_iv_quotient(hf_iv_max(x, y), hf_iv_constant(2.0 * sqrt(r)));
    vec2 to = hf_iv_sqrt(hf_iv_min(x, y));
    return hf_iv_square(hf_iv_hull(from, to));
}

// x - y where the stripe test x - r <= y <= x + r may hold, as the point form computes it: cut
// to [-|r|, |r|] widened by the rounding of x - r and x + r (sardef_interval.cpp says why).
vec2 hf_iv_sardef_stripe_difference(vec2 x, vec2 y, float r, float m) {
    vec2 reach = hf_iv_widen_by(vec2(-abs(r), abs(r)), m + abs(r));
    return clamp(hf_iv_sub(x, y), reach.x, reach.y);
}

// The discriminant b^2 - 8c of both stripe blends inside the stripe: 8 r^2 - 4 (x - y)^2,
// widened by the rounding of hf_sardef_stripe_discriminant, which computes it in this form (its
// magnitude 8 r^2 + 4 (x - y)^2, plus m |r| for the subtraction). The C++ twin widens by the
// magnitude of b * b - 8 * c, the reference's form that its point form keeps: in float that
// widening (about 16 x^2 ulps) reached below 0 for operands of -3 and r = 0.03, and the bound
// took the "no root" 0: a lamp's boxes far from it got 0 as upper bound.
vec2 hf_iv_sardef_stripe_discriminant(vec2 x, vec2 y, float r) {
    float m = max(max(abs(x.x), abs(x.y)), max(abs(y.x), abs(y.y)));
    vec2 d = hf_iv_sardef_stripe_difference(x, y, r, m);
    vec2 exact = hf_iv_sub(vec2(8.0 * r * r), hf_iv_mul(vec2(4.0), hf_iv_square(d)));
    float dm = max(abs(d.x), abs(d.y));
    return hf_iv_widen_by(exact, 16.0 * (8.0 * r * r + 4.0 * dm * dm + m * abs(r)));
}

// hf_sardef_stripe_intersection over the box; 0 where the discriminant may be negative.
// (hf_sardef_stripe_union(x, y, r) is -hf_sardef_stripe_intersection(-x, -y, r).)
vec2 hf_iv_sardef_stripe_intersection(vec2 x, vec2 y, float r) {
    vec2 discriminant = hf_iv_sardef_stripe_discriminant(x, y, r);
    vec2 hull = HF_IV_NO_BRANCH;
    if (discriminant.x < 0.0) {
        hull = hf_iv_hull(hull, vec2(0.0));
    }
    if (discriminant.y >= 0.0) {
        vec2 minus_b = hf_iv_sub(hf_iv_mul(vec2(2.0), hf_iv_add(x, y)), vec2(4.0 * r));
        hull = hf_iv_hull(hull, hf_iv_mul(hf_iv_add(minus_b, hf_iv_clamped_sqrt(discriminant)),
                                          vec2(0.25)));
    }
    return hf_iv_branches(hull);
}

// The zero band of both operations and its edge: 0, x where |y| may be below zero, y where |x|
// may be.
vec2 hf_iv_sardef_zero_band(vec2 x, vec2 y, vec2 hull) {
    vec2 ax = hf_iv_abs(x);
    vec2 ay = hf_iv_abs(y);
    if (ax.x <= HF_SARDEF_ZERO || ay.x <= HF_SARDEF_ZERO) {
        hull = hf_iv_hull(hull, vec2(0.0));
    }
    if (ay.x < HF_SARDEF_ZERO) {
        hull = hf_iv_hull(hull, x);
    }
    if (ax.x < HF_SARDEF_ZERO) {
        hull = hf_iv_hull(hull, y);
    }
    return hull;
}

// The unbounded blend of angle alpha of x, y of one sign: lower_root(a, b, c) where
// t < x / y < 1/t, x where x / y >= 1/t, y where x / y <= t; t = tan(alpha) as `tan_alpha`,
// widened as `t`.
vec2 hf_iv_sardef_angle_blend(vec2 x, vec2 y, float tan_alpha, vec2 t, vec2 a, vec2 b, vec2 c,
                              vec2 hull) {
    vec2 g = hf_iv_constant(hf_sardef_reciprocal(tan_alpha));
    vec2 gt = hf_iv_quotient(x, y);
    if (hf_iv_may_less(gt, g) && hf_iv_may_less(t, gt)) {
        hull = hf_iv_hull(hull, hf_iv_sardef_lower_root(a, b, c));
    }
    if (hf_iv_may_less_equal(g, gt)) {
        hull = hf_iv_hull(hull, x);
    }
    if (hf_iv_may_less_equal(gt, t)) {
        hull = hf_iv_hull(hull, y);
    }
    return hull;
}

// The bounded blend of radius r for x, y of one sign (s = +1 both positive, -1 both negative),
// in the terms of hf_sardef_intersection for sx = s x, sy = s y (the union's branches are the
// same comparisons of -x and -y).
vec2 hf_iv_sardef_bounded_blend(vec2 x, vec2 y, float r, float s, vec2 hull) {
    vec2 sx = hf_iv_mul(vec2(s), x);
    vec2 sy = hf_iv_mul(vec2(s), y);
    vec2 two_r = hf_iv_constant(2.0 * r);
    vec2 one_r = hf_iv_constant(r);
    vec2 lim = hf_iv_add(hf_iv_square(hf_iv_sub(sx, two_r)), hf_iv_square(hf_iv_sub(sy, two_r)));
    vec2 r_squared = hf_iv_constant(r * r);
    bool near_may = hf_iv_may_less_equal(sx, one_r) || hf_iv_may_less_equal(sy, one_r) ||
                    (hf_iv_may_less_equal(sx, two_r) && hf_iv_may_less_equal(sy, two_r) &&
                     hf_iv_may_less_equal(r_squared, lim));
    bool near_surely = sx.y <= one_r.x || sy.y <= one_r.x ||
                       (sx.y <= two_r.x && sy.y <= two_r.x && r_squared.y <= lim.x);
    if (near_may) {
        vec2 xx = hf_iv_quotient(hf_iv_square(sx), hf_iv_constant(4.0 * r));
        vec2 yy = hf_iv_quotient(hf_iv_square(sy), hf_iv_constant(4.0 * r));
        if (hf_iv_may_less_equal(xx, sy) && hf_iv_may_less_equal(yy, sx)) {
            hull = hf_iv_hull(hull, hf_iv_mul(vec2(s), hf_iv_sardef_corner_blend(sx, sy, r)));
        }
        if (hf_iv_may_less(sy, xx)) {
            hull = hf_iv_hull(hull, y);
        }
        if (hf_iv_may_less(sx, yy)) {
            hull = hf_iv_hull(hull, x);
        }
    }
    if (!near_surely) {
        vec2 diff = hf_iv_sub(sy, sx);
        if (hf_iv_may_less_equal(diff, one_r) && hf_iv_may_less_equal(hf_iv_neg(one_r), diff)) {
            hull = hf_iv_hull(hull,
                              hf_iv_mul(vec2(s), hf_iv_sardef_stripe_intersection(sx, sy, r)));
        }
        if (hf_iv_may_less(diff, hf_iv_neg(one_r))) {
            hull = hf_iv_hull(hull, y);
        }
        if (hf_iv_may_less(one_r, diff)) {
            hull = hf_iv_hull(hull, x);
        }
    }
    return hull;
}

// Whether r and alpha are single numbers the blends expect (r > 0 for the SARDEF operations,
// both finite); the evaluation gives up otherwise.
bool hf_iv_sardef_usable(vec2 r, vec2 alpha, bool positive_r) {
    bool usable = hf_iv_is_point(r) && hf_iv_is_point(alpha) && !isinf(r.x) && !isnan(r.x) &&
                  !isinf(alpha.x) && !isnan(alpha.x) && (!positive_r || r.x > 0.0);
    if (!usable) {
        hf_give_up();
    }
    return usable;
}

// hf_sardef_union over the box x times y.
vec2 hf_iv_sardef_union(vec2 x, vec2 y, vec2 r, vec2 alpha) {
    if (!hf_iv_sardef_usable(r, alpha, true)) {
        return hf_interval_unknown();
    }
    if (hf_iv_both_points(x, y)) {
        return hf_iv_exact(hf_sardef_union(x.x, y.x, r.x, alpha.x));
    }
    const float z = HF_SARDEF_ZERO;
    vec2 hull = hf_iv_sardef_zero_band(x, y, HF_IV_NO_BRANCH);
    if (x.y > z && y.x < -z) {
        hull = hf_iv_hull(hull, hf_iv_above(x, z));
    }
    if (y.y > z && x.x < -z) {
        hull = hf_iv_hull(hull, hf_iv_above(y, z));
    }
    if (x.y > z && y.y > z) {
        vec2 px = hf_iv_above(x, z);
        vec2 py = hf_iv_above(y, z);
        float tan_alpha = tan(alpha.x);
        vec2 t = hf_iv_constant(tan_alpha);
        vec2 a = hf_iv_sub(hf_iv_add(hf_iv_square(t), hf_iv_mul(vec2(2.0), t)), vec2(1.0));
        vec2 b = hf_iv_mul(hf_iv_mul(vec2(-2.0), t), hf_iv_add(px, py));
        vec2 c = hf_iv_add(hf_iv_square(px), hf_iv_square(py));
        hull = hf_iv_sardef_angle_blend(px, py, tan_alpha, t, a, b, c, hull);
    }
    if (x.x < -z && y.x < -z) {
        hull = hf_iv_sardef_bounded_blend(hf_iv_below(x, -z), hf_iv_below(y, -z), r.x, -1.0, hull);
    }
    return hf_iv_branches(hull);
}

// hf_sardef_intersection over the box x times y.
vec2 hf_iv_sardef_intersection(vec2 x, vec2 y, vec2 r, vec2 alpha) {
    if (!hf_iv_sardef_usable(r, alpha, true)) {
        return hf_interval_unknown();
    }
    if (hf_iv_both_points(x, y)) {
        return hf_iv_exact(hf_sardef_intersection(x.x, y.x, r.x, alpha.x));
    }
    const float z = HF_SARDEF_ZERO;
    vec2 hull = hf_iv_sardef_zero_band(x, y, HF_IV_NO_BRANCH);
    if (x.x < -z && y.y > z) {
        hull = hf_iv_hull(hull, hf_iv_below(x, -z));
    }
    if (y.x < -z && x.y > z) {
        hull = hf_iv_hull(hull, hf_iv_below(y, -z));
    }
    if (x.y > z && y.y > z) {
        hull = hf_iv_sardef_bounded_blend(hf_iv_above(x, z), hf_iv_above(y, z), r.x, 1.0, hull);
    }
    if (x.x < -z && y.x < -z) {
        vec2 nx = hf_iv_below(x, -z);
        vec2 ny = hf_iv_below(y, -z);
        float tan_alpha = tan(alpha.x);
        vec2 t = hf_iv_constant(tan_alpha);
        vec2 a = hf_iv_sub(hf_iv_sub(vec2(1.0), hf_iv_square(t)), hf_iv_mul(vec2(2.0), t));
        vec2 b = hf_iv_mul(hf_iv_mul(vec2(2.0), t), hf_iv_add(nx, ny));
        vec2 c = hf_iv_neg(hf_iv_add(hf_iv_square(nx), hf_iv_square(ny)));
        hull = hf_iv_sardef_angle_blend(nx, ny, tan_alpha, t, a, b, c, hull);
    }
    return hf_iv_branches(hull);
}

// hfDBlendInt (s = +1) or hfDBlendUni (s = -1) over the box, given the point form's value for
// single numbers (`at_point`).
vec2 hf_iv_sardef_stripe_blend(vec2 x, vec2 y, vec2 r, float s, float at_point) {
    if (!hf_iv_sardef_usable(r, vec2(0.0), false)) {
        return hf_interval_unknown();
    }
    if (hf_iv_both_points(x, y)) {
        return hf_iv_exact(at_point);
    }
    vec2 one_r = hf_iv_constant(r.x);
    vec2 diff = hf_iv_sub(y, x);
    vec2 hull = HF_IV_NO_BRANCH;
    if (hf_iv_may_less_equal(diff, one_r) && hf_iv_may_less_equal(hf_iv_neg(one_r), diff)) {
        vec2 sx = hf_iv_mul(vec2(s), x);
        vec2 sy = hf_iv_mul(vec2(s), y);
        hull = hf_iv_hull(hull, hf_iv_mul(vec2(s), hf_iv_sardef_stripe_intersection(sx, sy, r.x)));
    }
    // Outside the stripe both tests run in turn and the second wins (both hold only for r < 0).
    if (hf_iv_may_less(diff, hf_iv_neg(one_r)) && hf_iv_may_less_equal(diff, one_r)) {
        hull = hf_iv_hull(hull, s > 0.0 ? y : x);
    }
    if (hf_iv_may_less(one_r, diff)) {
        hull = hf_iv_hull(hull, s > 0.0 ? x : y);
    }
    // Neither holds only where x - r and x + r round to the same number.
    float magnitude = max(max(abs(x.x), abs(x.y)), abs(r.x));
    if (r.x < 0.0 && -2.0 * r.x <= HF_IV_REL * magnitude) {
        hull = hf_iv_hull(hull, vec2(0.0));
    }
    return hf_iv_branches(hull);
}
