// The SARDEF operations over intervals (docs/interval.md, "Branching library functions"). Twin:
// glsl/library/iv_sardef.glsl.
//
// Rationale: the point forms are cascades of `if (condition) return value;`. Over a box, a
// branch is taken when its condition may hold for some point of the box; the result is the hull
// of the taken branches, each bounded over the box (restricted to the signs its condition
// demands). Within each group of branches the conditions are complementary as the point forms
// compute them (x - r and x + r, x / y and the xx, yy of the corner test are the same values in
// every test of a group), so no group falls through to the point form's final `return 0` except
// where the zero band or its edge may be met.

#include <algorithm>
#include <cmath>

#include "hf2glsl/library/sardef.hpp"

namespace hf::library {
namespace {

/// The values taken by the branches of one box (empty until a branch is added).
struct Branches {
    Interval hull{k_inf, -k_inf};
    void add(Interval value) { hull = iv::hull(hull, value); }
    /// The hull; unknown when no branch was taken (only NaN gets there).
    Interval result() const { return hull.lo <= hull.hi ? hull : k_unknown_interval; }
};

/// Whether a < b, a <= b for some point of the box.
bool may_less(Interval a, Interval b) { return a.lo < b.hi; }
bool may_less_equal(Interval a, Interval b) { return a.lo <= b.hi; }

/// A constant of the point form, widened: the interval and point forms compute it apart.
Interval constant(double v) { return std::isfinite(v) ? iv::widen(iv::point(v)) : iv::point(v); }

/// The part of `a` above `v` (below `-v` for `below`); empty parts are never used.
Interval above(Interval a, double v) { return {std::max(a.lo, v), a.hi}; }
Interval below(Interval a, double v) { return {a.lo, std::min(a.hi, v)}; }

/// a / b for b of one sign (b.lo > 0 or b.hi < 0); unknown otherwise.
Interval quotient(Interval a, Interval b) {
    if (!(b.lo > 0.0 || b.hi < 0.0)) {
        return k_unknown_interval;
    }
    const double q[] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    const auto [lo, hi] = std::minmax({q[0], q[1], q[2], q[3]});
    return iv::widen({lo, hi});
}

/// sqrt(max(v, 0)), never below 0 (the widening of iv::sqrt can take its lower bound there).
Interval clamped_sqrt(Interval v) {
    IntervalStatus unused;
    return iv::max(iv::sqrt(iv::max(v, iv::point(0.0)), unused), iv::point(0.0));
}

/// lower_root(a, b, c) over intervals: 2c / (-b + sqrt(b^2 - 4ac)) where b <= 0, else
/// (-b - sqrt(b^2 - 4ac)) / (2a). Where -b + root may reach 0 over the box and a c < 0, the
/// first form is bounded by sqrt(c / -a) in size instead (root >= sqrt(-4ac)), with the sign of c.
Interval iv_lower_root(Interval a, Interval b, Interval c) {
    const Interval root =
        clamped_sqrt(iv::sub(iv::square(b), iv::mul(iv::mul(iv::point(4.0), a), c)));
    Branches out;
    if (b.lo <= 0.0) {
        const Interval denominator = iv::add(iv::neg(below(b, 0.0)), root);
        if (denominator.lo > 0.0) {
            out.add(quotient(iv::mul(iv::point(2.0), c), denominator));
        } else if (a.hi < 0.0 && c.lo >= 0.0) {
            out.add(iv::widen({0.0, std::sqrt(c.hi / -a.hi)}));
        } else if (a.lo > 0.0 && c.hi <= 0.0) {
            out.add(iv::widen({-std::sqrt(-c.lo / a.lo), 0.0}));
        } else {
            out.add(k_unknown_interval);
        }
    }
    if (b.hi > 0.0) {
        out.add(quotient(iv::sub(iv::neg(above(b, 0.0)), root), iv::mul(iv::point(2.0), a)));
    }
    return out.result();
}

/// corner_blend(x, y, r) for x, y > 0: its bisection keeps m between max(x, y) / (2 sqrt(r)) and
/// sqrt(min(x, y)), so the value m^2 lies between their squares.
Interval iv_corner_blend(Interval x, Interval y, double r) {
    IntervalStatus unused;
    const Interval from = quotient(iv::max(x, y), constant(2.0 * std::sqrt(r)));
    const Interval to = iv::sqrt(iv::min(x, y), unused);
    return iv::square(iv::hull(from, to));
}

/// x - y where the stripe test x - r <= y <= x + r may hold, as the point form computes it: cut
/// to [-|r|, |r|] widened by the rounding of x - r and x + r. The stripe branch is taken only
/// there, so its discriminant 8 r^2 - 4 (x - y)^2 stays near 4 r^2 or above: without the cut, a
/// box whose operands differ by more than sqrt(2) r somewhere would add the "no root" 0 of the
/// point form, which no point of the stripe reaches (the lamp of models/corpus/ was marched
/// point by point wherever two of its parts were at similar distances).
Interval stripe_difference(Interval x, Interval y, double r) {
    const double m = std::max({std::abs(x.lo), std::abs(x.hi), std::abs(y.lo), std::abs(y.hi)});
    const Interval reach = iv::widen(Interval{-std::abs(r), std::abs(r)}, m + std::abs(r));
    const Interval d = iv::sub(x, y);
    return {std::clamp(d.lo, reach.lo, reach.hi), std::clamp(d.hi, reach.lo, reach.hi)};
}

/// The discriminant b^2 - 8c of both stripe blends inside the stripe: 8 r^2 - 4 (x - y)^2,
/// widened by the rounding of the point form's b * b - 8 * c (magnitude b^2 + 8 (x^2 + y^2 + r^2
/// + 2|x|r + 2|y|r)).
Interval stripe_discriminant(Interval x, Interval y, double r) {
    const Interval exact = iv::sub(iv::point(8.0 * r * r),
                                   iv::mul(iv::point(4.0), iv::square(stripe_difference(x, y, r))));
    const double m = std::max({std::abs(x.lo), std::abs(x.hi), std::abs(y.lo), std::abs(y.hi)});
    const double b = 4.0 * m + 4.0 * std::abs(r);
    return iv::widen(exact, 16.0 * (b * b + 8.0 * (2.0 * m * m + r * r + 4.0 * m * std::abs(r))));
}

/// stripe_intersection over the box: (2x + 2y - 4r + sqrt(disc)) / 4; 0 where the
/// discriminant may be negative. (stripe_union(x, y, r) is -stripe_intersection(-x, -y, r).)
Interval iv_stripe_intersection(Interval x, Interval y, double r) {
    const Interval discriminant = stripe_discriminant(x, y, r);
    Branches out;
    if (discriminant.lo < 0.0) {
        out.add(iv::point(0.0));
    }
    if (discriminant.hi >= 0.0) {
        const Interval minus_b =
            iv::sub(iv::mul(iv::point(2.0), iv::add(x, y)), iv::point(4.0 * r));
        out.add(iv::mul(iv::add(minus_b, clamped_sqrt(discriminant)), iv::point(0.25)));
    }
    return out.result();
}

/// The zero band of both operations and its edge: 0, x where |y| may be below zero, y where |x|
/// may be.
void add_zero_band(Interval x, Interval y, Branches& out) {
    const Interval ax = iv::abs(x);
    const Interval ay = iv::abs(y);
    if (ax.lo <= k_sardef_zero || ay.lo <= k_sardef_zero) {
        out.add(iv::point(0.0));
    }
    if (ay.lo < k_sardef_zero) {
        out.add(x);
    }
    if (ax.lo < k_sardef_zero) {
        out.add(y);
    }
}

/// The unbounded blend of angle alpha of x, y of one sign (x / y > 0): lower_root(a, b, c) where
/// t < x / y < 1/t, x where x / y >= 1/t, y where x / y <= t.
/// t = tan(alpha) as `tan_alpha` computes it, widened as `t`.
void add_angle_blend(Interval x, Interval y, double tan_alpha, Interval t, Interval a, Interval b,
                     Interval c, Branches& out) {
    const Interval g = constant(sardef_reciprocal(tan_alpha));
    const Interval gt = quotient(x, y);
    if (may_less(gt, g) && may_less(t, gt)) {
        out.add(iv_lower_root(a, b, c));
    }
    if (may_less_equal(g, gt)) {
        out.add(x);
    }
    if (may_less_equal(gt, t)) {
        out.add(y);
    }
}

/// The bounded blend of radius r for x, y of one sign (`s` = +1 for both positive, -1 for both
/// negative; s x, s y > 0): the corner blend between the parabolas, else the stripe, x or y
/// outside them. Written in the terms of int_sardef_1 (s = +1) for sx = s x, sy = s y: the
/// union's branches (s = -1) are the same comparisons of -x and -y, with
/// -corner_blend(-x, -y) and stripe_union(x, y) = -stripe_intersection(-x, -y).
void add_bounded_blend(Interval x, Interval y, double r, double s, Branches& out) {
    const Interval sx = iv::mul(iv::point(s), x);
    const Interval sy = iv::mul(iv::point(s), y);
    const Interval two_r = constant(2.0 * r);
    const Interval one_r = constant(r);
    const Interval lim = iv::add(iv::square(iv::sub(sx, two_r)), iv::square(iv::sub(sy, two_r)));
    const Interval r_squared = constant(r * r);
    const bool near_may =
        may_less_equal(sx, one_r) || may_less_equal(sy, one_r) ||
        (may_less_equal(sx, two_r) && may_less_equal(sy, two_r) && may_less_equal(r_squared, lim));
    const bool near_surely = sx.hi <= one_r.lo || sy.hi <= one_r.lo ||
                             (sx.hi <= two_r.lo && sy.hi <= two_r.lo && r_squared.hi <= lim.lo);
    if (near_may) {
        const Interval xx = quotient(iv::square(sx), constant(4.0 * r));
        const Interval yy = quotient(iv::square(sy), constant(4.0 * r));
        if (may_less_equal(xx, sy) && may_less_equal(yy, sx)) {
            out.add(iv::mul(iv::point(s), iv_corner_blend(sx, sy, r)));
        }
        if (may_less(sy, xx)) {
            out.add(y);
        }
        if (may_less(sx, yy)) {
            out.add(x);
        }
    }
    if (!near_surely) {
        const Interval diff = iv::sub(sy, sx);
        if (may_less_equal(diff, one_r) && may_less_equal(iv::neg(one_r), diff)) {
            out.add(iv::mul(iv::point(s), iv_stripe_intersection(sx, sy, r)));
        }
        if (may_less(diff, iv::neg(one_r))) {
            out.add(y);
        }
        if (may_less(one_r, diff)) {
            out.add(x);
        }
    }
}

/// Whether r and alpha give the blends the point form expects (r > 0, both finite).
bool usable(double r, double alpha, IntervalStatus& status) {
    if (r > 0.0 && std::isfinite(r) && std::isfinite(alpha)) {
        return true;
    }
    status.give_up();
    return false;
}

/// hfDBlendInt (s = +1) or hfDBlendUni (s = -1) over the box: the stripe |y - x| <= r blends,
/// outside it the smaller operand for s = +1 and the larger for s = -1.
Interval iv_stripe_blend(Interval x, Interval y, double r, double s, IntervalStatus& status) {
    if (iv::is_point(x) && iv::is_point(y)) {
        return iv::point(s > 0.0 ? blend_intersection(x.lo, y.lo, r) : blend_union(x.lo, y.lo, r));
    }
    if (!std::isfinite(r)) {
        status.give_up();
        return k_unknown_interval;
    }
    const Interval one_r = constant(r);
    const Interval diff = iv::sub(y, x);
    Branches out;
    if (may_less_equal(diff, one_r) && may_less_equal(iv::neg(one_r), diff)) {
        const Interval sx = iv::mul(iv::point(s), x);
        const Interval sy = iv::mul(iv::point(s), y);
        out.add(iv::mul(iv::point(s), iv_stripe_intersection(sx, sy, r)));
    }
    // Outside the stripe both tests run in turn and the second wins (both hold only for r < 0).
    if (may_less(diff, iv::neg(one_r)) && may_less_equal(diff, one_r)) {
        out.add(s > 0.0 ? y : x);
    }
    if (may_less(one_r, diff)) {
        out.add(s > 0.0 ? x : y);
    }
    // Neither holds only where x - r and x + r round to the same number.
    const double magnitude = std::max({std::abs(x.lo), std::abs(x.hi), std::abs(r)});
    if (r < 0.0 && -2.0 * r <= 0x1p-48 * magnitude) {
        out.add(iv::point(0.0));
    }
    return out.result();
}

} // namespace

Interval iv_sardef_union(Interval x, Interval y, double r, double alpha, IntervalStatus& status) {
    if (iv::is_point(x) && iv::is_point(y)) {
        return iv::point(sardef_union(x.lo, y.lo, r, alpha));
    }
    if (!usable(r, alpha, status)) {
        return k_unknown_interval;
    }
    Branches out;
    add_zero_band(x, y, out);
    const double z = k_sardef_zero;
    if (x.hi > z && y.lo < -z) {
        out.add(above(x, z));
    }
    if (y.hi > z && x.lo < -z) {
        out.add(above(y, z));
    }
    if (x.hi > z && y.hi > z) {
        const Interval px = above(x, z);
        const Interval py = above(y, z);
        const double tan_alpha = std::tan(alpha);
        const Interval t = constant(tan_alpha);
        const Interval a =
            iv::sub(iv::add(iv::square(t), iv::mul(iv::point(2.0), t)), iv::point(1.0));
        const Interval b = iv::mul(iv::mul(iv::point(-2.0), t), iv::add(px, py));
        const Interval c = iv::add(iv::square(px), iv::square(py));
        add_angle_blend(px, py, tan_alpha, t, a, b, c, out);
    }
    if (x.lo < -z && y.lo < -z) {
        add_bounded_blend(below(x, -z), below(y, -z), r, -1.0, out);
    }
    return out.result();
}

Interval iv_sardef_intersection(Interval x, Interval y, double r, double alpha,
                                IntervalStatus& status) {
    if (iv::is_point(x) && iv::is_point(y)) {
        return iv::point(sardef_intersection(x.lo, y.lo, r, alpha));
    }
    if (!usable(r, alpha, status)) {
        return k_unknown_interval;
    }
    Branches out;
    add_zero_band(x, y, out);
    const double z = k_sardef_zero;
    if (x.lo < -z && y.hi > z) {
        out.add(below(x, -z));
    }
    if (y.lo < -z && x.hi > z) {
        out.add(below(y, -z));
    }
    if (x.hi > z && y.hi > z) {
        add_bounded_blend(above(x, z), above(y, z), r, 1.0, out);
    }
    if (x.lo < -z && y.lo < -z) {
        const Interval nx = below(x, -z);
        const Interval ny = below(y, -z);
        const double tan_alpha = std::tan(alpha);
        const Interval t = constant(tan_alpha);
        const Interval a =
            iv::sub(iv::sub(iv::point(1.0), iv::square(t)), iv::mul(iv::point(2.0), t));
        const Interval b = iv::mul(iv::mul(iv::point(2.0), t), iv::add(nx, ny));
        const Interval c = iv::neg(iv::add(iv::square(nx), iv::square(ny)));
        add_angle_blend(nx, ny, tan_alpha, t, a, b, c, out);
    }
    return out.result();
}

Interval iv_blend_union(Interval x, Interval y, double r, IntervalStatus& status) {
    return iv_stripe_blend(x, y, r, -1.0, status);
}

Interval iv_blend_intersection(Interval x, Interval y, double r, IntervalStatus& status) {
    return iv_stripe_blend(x, y, r, 1.0, status);
}

} // namespace hf::library
