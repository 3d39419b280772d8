// Tape forms of LIBRARY.md section 6 (hf2glsl/library/distance.cpp and sardef.cpp, line for
// line). The C divisions of that code are exact_divide; its early returns are a chain of
// Selects (FirstOf); its loops (hfDEllipsoid's Newton steps, the SARDEF corner's bisection) are
// unrolled.

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "hf2glsl/library/sardef.hpp"
#include "hf2glsl/tape/expand.hpp"

namespace hf::tape {

namespace {

/// Newton steps of hfDEllipsoid and its early stop (distance.cpp).
constexpr int k_ellipsoid_steps = 128;
constexpr double k_ellipsoid_tolerance = 1e-6;
/// Bisection steps of the SARDEF corner blend (sardef.cpp).
constexpr int k_sardef_steps = 64;

// A chain of `if (condition) return value;` in order: the first that holds.
class FirstOf {
  public:
    void add(V condition, V value) { cases_.emplace_back(condition, value); }
    V otherwise(V value) const {
        for (auto it = cases_.rbegin(); it != cases_.rend(); ++it) {
            value = select(it->first, it->second, value);
        }
        return value;
    }

  private:
    std::vector<std::pair<V, V>> cases_;
};

V3 relative(const Call& call) { return point(call, 0) - point(call, 1); }

V cone_distance(V axial, V u, V v, V r) {
    const V tau = atan(r);
    return -(sqrt_nonnegative(square(u) + square(v)) * cos(tau) - abs(axial) * sin(tau));
}

V torus_distance(V axial, V u, V v, V ring, V tube) {
    const V radial = sqrt_nonnegative(square(u) + square(v)) - ring;
    return -(sqrt_nonnegative(square(radial) + square(axial)) - tube);
}

template <int Axis> Reg d_cone(Call& call) {
    const AlongAxis d = along_axis<Axis>(relative(call));
    return cone_distance(d.axial, d.u, d.v, real(call, 2)).r;
}

template <int Axis> Reg d_torus(Call& call) {
    const AlongAxis d = along_axis<Axis>(relative(call));
    return torus_distance(d.axial, d.u, d.v, real(call, 2), real(call, 3)).r;
}

Reg d_cylinder(Call& call) {
    const V3 axis = point(call, 2);
    if (!axis.x.constant() || !axis.y.constant() || !axis.z.constant()) {
        call.reason = "with an axis that depends on the point has no tape form yet";
        return k_none;
    }
    const V u2 = dot3(axis.x, axis.y, axis.z);
    if (u2.value() == 0.0) {
        call.tape.fail();
        return u2.r;
    }
    // glm::cross(axis, b).
    const V3 b = point(call, 1) - point(call, 0);
    const V3 cp{axis.y * b.z - b.y * axis.z, axis.z * b.x - b.z * axis.x,
                axis.x * b.y - b.x * axis.y};
    return (real(call, 3) - sqrt_nonnegative(exact_divide(dot3(cp.x, cp.y, cp.z), u2))).r;
}

// std::max({a, b, c}): the first of the largest.
V max3(V a, V b, V c) {
    const V ab = select(less(a, b), b, a);
    return select(less(ab, c), c, ab);
}

Reg d_ellipsoid(Call& call) {
    const V a = real(call, 2);
    const V b = real(call, 3);
    const V c = real(call, 4);
    const V degenerate = logical_or(logical_or(tiny(a), tiny(b)), tiny(c));
    if (degenerate.constant() && degenerate.value() != 0.0) {
        return a.k(k_sentinel).r;
    }
    const V3 p = point(call, 0);
    const V3 center = point(call, 1);
    const V3 d = p - center;
    const V3 axes2{square(a), square(b), square(c)};
    const V3 weighted{axes2.x * d.x * d.x, axes2.y * d.y * d.y, axes2.z * d.z * d.z};
    const V3 ratio{exact_divide(d.x, a), exact_divide(d.y, b), exact_divide(d.z, c)};
    const V inside = less(dot3(ratio.x, ratio.y, ratio.z), a.k(1.0));
    V t = select(inside, a.k(0.0), max3(a, b, c) * sqrt_nonnegative(dot3(d.x, d.y, d.z)));
    // Once |s| < tolerance the step keeps t, so the next step finds the same s and keeps it
    // too: the CPU code's break needs no flag of its own.
    for (int i = 0; i < k_ellipsoid_steps; ++i) {
        const V3 pqr{t + axes2.x, t + axes2.y, t + axes2.z};
        const V3 sq{square(pqr.x), square(pqr.y), square(pqr.z)};
        const V s = sq.x * sq.y * sq.z - weighted.x * sq.y * sq.z - weighted.y * sq.x * sq.z -
                    weighted.z * sq.x * sq.y;
        const V pq = pqr.x * pqr.y;
        const V pr = pqr.x * pqr.z;
        const V qr = pqr.y * pqr.z;
        const V ds = 2.0 * (pq * pqr.z * (qr + pr + pq) - weighted.x * qr * (pqr.y + pqr.z) -
                            weighted.y * pr * (pqr.x + pqr.z) - weighted.z * pq * (pqr.x + pqr.y));
        t = select(less(abs(s), s.k(k_ellipsoid_tolerance)), t, t - exact_divide(s, ds));
    }
    const V3 closest{exact_divide(axes2.x * p.x + t * center.x, t + axes2.x),
                     exact_divide(axes2.y * p.y + t * center.y, t + axes2.y),
                     exact_divide(axes2.z * p.z + t * center.z, t + axes2.z)};
    const V3 off = closest - p;
    const V distance = sqrt_nonnegative(dot3(off.x, off.y, off.z));
    return unless_degenerate(degenerate, select(inside, distance, -distance)).r;
}

// The SARDEF pieces of sardef.cpp; r is a constant there (as the interval forms need).

V lower_root(V a, V b, V c) {
    const V discriminant = square(b) - 4.0 * a * c;
    const V root = sqrt_nonnegative(select(less(discriminant, b.k(0.0)), b.k(0.0), discriminant));
    return select(less_equal(b, b.k(0.0)), exact_divide(2.0 * c, -b + root),
                  exact_divide(-b - root, 2.0 * a));
}

V corner_blend(V x, V y, double r) {
    const double sqrt_r = std::sqrt(r);
    V lo = exact_divide(select(less(x, y), y, x), x.k(2.0 * sqrt_r));
    V hi = sqrt_nonnegative(select(less(y, x), y, x));
    for (int i = 0; i < k_sardef_steps; ++i) {
        const V m = 0.5 * (lo + hi);
        const V c = 2.0 * sqrt_r * m;
        const V dx = x - c;
        const V dy = y - c;
        const V inside = less_equal(sqrt_nonnegative(square(dx) + square(dy)), c - m * m);
        lo = select(inside, m, lo);
        hi = select(inside, hi, m);
    }
    return square(0.5 * (lo + hi));
}

V stripe_union(V x, V y, V r) {
    const V b = -2.0 * x - 4.0 * r - 2.0 * y;
    const V c = x * x + y * y + r * r + 2.0 * x * r + 2.0 * y * r;
    const V discriminant = b * b - 8.0 * c;
    return select(less_equal(x.k(0.0), discriminant),
                  plain_divide(-b - sqrt_nonnegative(discriminant), 4.0), x.k(0.0));
}

V stripe_intersection(V x, V y, V r) {
    const V b = -2.0 * x + 4.0 * r - 2.0 * y;
    const V c = x * x + y * y + r * r - 2.0 * x * r - 2.0 * y * r;
    const V discriminant = b * b - 8.0 * c;
    return select(less_equal(x.k(0.0), discriminant),
                  plain_divide(-b + sqrt_nonnegative(discriminant), 4.0), x.k(0.0));
}

// The signs and zeros of x and y the SARDEF operations branch on.
struct Signs {
    V x_zero, y_zero, x_positive, x_negative, y_positive, y_negative, neither_zero;
};

Signs signs(V x, V y) {
    const V zero = x.k(0.0);
    const V threshold = x.k(library::k_sardef_zero);
    const V ax = abs(x);
    const V ay = abs(y);
    return {less(ax, threshold),
            less(ay, threshold),
            less(zero, x),
            less(x, zero),
            less(zero, y),
            less(y, zero),
            logical_and(less(threshold, ay), less(threshold, ax))};
}

// r and alpha of a SARDEF call, which must be constants.
bool sardef_constants(Call& call, double& r, double& alpha) {
    if (!real(call, 2).constant() || !real(call, 3).constant()) {
        call.reason = "with r or alpha that depend on the point has no tape form yet";
        return false;
    }
    r = real(call, 2).value();
    alpha = real(call, 3).value();
    return true;
}

V sardef_union(V x, V y, double r_value, double alpha) {
    const V r = x.k(r_value);
    const Signs s = signs(x, y);
    const V zero = x.k(0.0);
    FirstOf first;
    first.add(logical_and(s.x_zero, s.y_zero), zero);
    first.add(logical_and(s.x_zero, s.y_positive), y);
    first.add(logical_and(s.x_zero, s.y_negative), zero);
    first.add(logical_and(s.y_zero, s.x_positive), x);
    first.add(logical_and(s.y_zero, s.x_negative), zero);
    first.add(logical_and(s.neither_zero, logical_and(s.y_positive, s.x_negative)), y);
    first.add(logical_and(s.neither_zero, logical_and(s.x_positive, s.y_negative)), x);
    const V both_positive = logical_and(s.neither_zero, logical_and(s.x_positive, s.y_positive));
    const double t = std::tan(alpha);
    const V tv = x.k(t);
    const V g = x.k(library::sardef_reciprocal(t));
    const V gt = exact_divide(x, y);
    first.add(logical_and(both_positive, logical_and(less(gt, g), less(tv, gt))),
              lower_root(x.k(t * t + 2.0 * t - 1.0), -2.0 * tv * (x + y), x * x + y * y));
    first.add(logical_and(both_positive, less_equal(g, gt)), x);
    first.add(logical_and(both_positive, less_equal(gt, tv)), y);
    const V both_negative = logical_and(s.neither_zero, logical_and(s.x_negative, s.y_negative));
    const V lim = (x + 2.0 * r) * (x + 2.0 * r) + (y + 2.0 * r) * (y + 2.0 * r);
    const V corner =
        logical_or(logical_or(less_equal(-r, x), less_equal(-r, y)),
                   logical_and(logical_and(less_equal(-2.0 * r, x), less_equal(-2.0 * r, y)),
                               less_equal(r * r, lim)));
    const V near = logical_and(both_negative, corner);
    const V far = logical_and(both_negative, logical_not(corner));
    const V xx = exact_divide(-x * x, 4.0 * r);
    const V yy = exact_divide(-y * y, 4.0 * r);
    first.add(logical_and(near, logical_and(less_equal(x, yy), less_equal(y, xx))),
              -corner_blend(-x, -y, r_value));
    first.add(logical_and(near, less(xx, y)), y);
    first.add(logical_and(near, less(yy, x)), x);
    first.add(logical_and(far, logical_and(less_equal(y, x + r), less_equal(x - r, y))),
              stripe_union(x, y, r));
    first.add(logical_and(far, less(y, x - r)), x);
    first.add(logical_and(far, less(x + r, y)), y);
    return first.otherwise(zero);
}

V sardef_intersection(V x, V y, double r_value, double alpha) {
    const V r = x.k(r_value);
    const Signs s = signs(x, y);
    const V zero = x.k(0.0);
    FirstOf first;
    first.add(logical_and(s.x_zero, s.y_zero), zero);
    first.add(logical_and(s.y_zero, s.x_positive), zero);
    first.add(logical_and(s.y_zero, s.x_negative), x);
    first.add(logical_and(s.x_zero, s.y_positive), zero);
    first.add(logical_and(s.x_zero, s.y_negative), y);
    first.add(logical_and(s.neither_zero, logical_and(s.x_negative, s.y_positive)), x);
    first.add(logical_and(s.neither_zero, logical_and(s.y_negative, s.x_positive)), y);
    const V both_positive = logical_and(s.neither_zero, logical_and(s.x_positive, s.y_positive));
    const V lim = (x - 2.0 * r) * (x - 2.0 * r) + (y - 2.0 * r) * (y - 2.0 * r);
    const V corner =
        logical_or(logical_or(less_equal(x, r), less_equal(y, r)),
                   logical_and(logical_and(less_equal(x, 2.0 * r), less_equal(y, 2.0 * r)),
                               less_equal(r * r, lim)));
    const V near = logical_and(both_positive, corner);
    const V far = logical_and(both_positive, logical_not(corner));
    const V xx = exact_divide(x * x, 4.0 * r);
    const V yy = exact_divide(y * y, 4.0 * r);
    first.add(logical_and(near, logical_and(less_equal(xx, y), less_equal(yy, x))),
              corner_blend(x, y, r_value));
    first.add(logical_and(near, less(y, xx)), y);
    first.add(logical_and(near, less(x, yy)), x);
    first.add(logical_and(far, logical_and(less_equal(y, x + r), less_equal(x - r, y))),
              stripe_intersection(x, y, r));
    first.add(logical_and(far, less(y, x - r)), y);
    first.add(logical_and(far, less(x + r, y)), x);
    const V both_negative = logical_and(s.neither_zero, logical_and(s.x_negative, s.y_negative));
    const double t = std::tan(alpha);
    const V tv = x.k(t);
    const V g = x.k(library::sardef_reciprocal(t));
    const V gt = exact_divide(x, y);
    first.add(logical_and(both_negative, logical_and(less(gt, g), less(tv, gt))),
              lower_root(x.k(1.0 - t * t - 2.0 * t), 2.0 * tv * (x + y), -x * x - y * y));
    first.add(logical_and(both_negative, less_equal(g, gt)), x);
    first.add(logical_and(both_negative, less_equal(gt, tv)), y);
    return first.otherwise(zero);
}

// hfDUni, hfDInt and hfDSub (sardef_intersection(x, -y)).
enum class Sardef { Union, Intersection, Subtraction };

template <Sardef Kind> Reg d_sardef(Call& call) {
    double r = 0.0;
    double alpha = 0.0;
    if (!sardef_constants(call, r, alpha)) {
        return k_none;
    }
    const V x = real(call, 0);
    const V y = real(call, 1);
    return (Kind == Sardef::Union          ? sardef_union(x, y, r, alpha)
            : Kind == Sardef::Intersection ? sardef_intersection(x, y, r, alpha)
                                           : sardef_intersection(x, -y, r, alpha))
        .r;
}

// blend_union and blend_intersection: the stripe between y = x - r and y = x + r, else the
// later of the two assignments that holds.
template <bool Union> Reg d_blend(Call& call) {
    const V x = real(call, 0);
    const V y = real(call, 1);
    const V r = real(call, 2);
    const V zero = x.k(0.0);
    const V below = less(y, x - r);
    const V above = less(x + r, y);
    const V outside = select(above, Union ? y : x, select(below, Union ? x : y, zero));
    const V band = logical_and(less_equal(y, x + r), less_equal(x - r, y));
    return select(band, Union ? stripe_union(x, y, r) : stripe_intersection(x, y, r), outside).r;
}

constexpr ExpansionRow k_rows[] = {
    {"hfdconex", d_cone<0>},
    {"hfdconey", d_cone<1>},
    {"hfdconez", d_cone<2>},
    {"hfdtorusx", d_torus<0>},
    {"hfdtorusy", d_torus<1>},
    {"hfdtorusz", d_torus<2>},
    {"hfdcylinder", d_cylinder},
    {"hfdellipsoid", d_ellipsoid},
    {"hfduni", d_sardef<Sardef::Union>},
    {"hfdint", d_sardef<Sardef::Intersection>},
    {"hfdsub", d_sardef<Sardef::Subtraction>},
    {"hfdblenduni", d_blend<true>},
    {"hfdblendint", d_blend<false>},
};

} // namespace

std::span<const ExpansionRow> distance_expansions() { return k_rows; }

} // namespace hf::tape
