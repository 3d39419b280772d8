// LIBRARY.md section 6: distance-based primitives, the SARDEF set operations (Fayolle 2004,
// sardf.c: uni_sardef_1, int_sardef_1) and hfSawtooth. Twins: glsl/library/d_*.glsl and
// sawtooth.glsl (file named in each row); shared pieces in glsl/library/distance_shapes.glsl and
// sardef.glsl.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"
#include "hf2glsl/library/sardef.hpp"

namespace hf {
namespace {

using glm::dvec2;
using glm::dvec3;
using library::Args;
using library::k_center;
using library::k_point;
using library::k_real;
using library::point;
using library::sardef_intersection;
using library::sardef_union;

/// Newton steps of hfDEllipsoid and the residual that ends them early (hfDEllipsoid.c).
constexpr int k_ellipsoid_steps = 128;
constexpr double k_ellipsoid_tolerance = 1e-6;
/// pi as hfSawtooth uses it (M_PI).
constexpr double k_pi = 3.14159265358979323846;

// Shared pieces of the distance primitives (twin: distance_shapes.glsl). `axial` is the
// coordinate along the axis, `u` and `v` the two others, all relative to the centre.

/// Minus the distance to the double cone of half-angle atan(r) about the axis.
double cone_distance(double axial, double u, double v, double r) {
    const double tau = std::atan(r);
    return -(std::sqrt(u * u + v * v) * std::cos(tau) - std::abs(axial) * std::sin(tau));
}

/// Minus the distance to the torus with ring radius `ring` about the axis and tube radius `tube`.
double torus_distance(double axial, double u, double v, double ring, double tube) {
    const double radial = std::sqrt(u * u + v * v) - ring;
    return -(std::sqrt(radial * radial + axial * axial) - tube);
}

// SARDEF pieces (twin: sardef.glsl).

// The functions, in LIBRARY.md order.

double eval_d_cone_x(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cone_distance(d.x, d.y, d.z, args[2].real);
}

double eval_d_cone_y(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cone_distance(d.y, d.x, d.z, args[2].real);
}

double eval_d_cone_z(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cone_distance(d.z, d.x, d.y, args[2].real);
}

/// R minus the distance to the line through `center` along `u`; fails when u = 0.
double eval_d_cylinder(Args args, EvalStatus& status) {
    const dvec3 axis = point(args[2]);
    const double u2 = glm::dot(axis, axis);
    if (u2 == 0.0) {
        status.fail("hfDCylinder: axis of zero length");
        return 0.0;
    }
    const dvec3 cp = glm::cross(axis, point(args[1]) - point(args[0]));
    return args[3].real - std::sqrt(glm::dot(cp, cp) / u2);
}

/// Signed distance to the ellipsoid surface, positive inside: Newton's method on the Lagrange
/// parameter t of the closest point, from t = 0 inside and from max(a, b, c) |d| outside.
double eval_d_ellipsoid(Args args, EvalStatus&) {
    const double a = args[2].real;
    const double b = args[3].real;
    const double c = args[4].real;
    if (std::abs(a) < k_eps || std::abs(b) < k_eps || std::abs(c) < k_eps) {
        return k_sentinel;
    }
    const dvec3 p = point(args[0]);
    const dvec3 center = point(args[1]);
    const dvec3 d = p - center;
    const dvec3 axes2(a * a, b * b, c * c);
    const dvec3 weighted = axes2 * d * d;
    const dvec3 ratio = d / dvec3(a, b, c);
    const bool inside = glm::dot(ratio, ratio) < 1.0;
    double t = inside ? 0.0 : std::max({a, b, c}) * glm::length(d);
    for (int i = 0; i < k_ellipsoid_steps; ++i) {
        const dvec3 pqr = dvec3(t) + axes2;
        const dvec3 sq = pqr * pqr;
        const double s = sq.x * sq.y * sq.z - weighted.x * sq.y * sq.z - weighted.y * sq.x * sq.z -
                         weighted.z * sq.x * sq.y;
        if (std::abs(s) < k_ellipsoid_tolerance) {
            break;
        }
        const double pq = pqr.x * pqr.y;
        const double pr = pqr.x * pqr.z;
        const double qr = pqr.y * pqr.z;
        const double ds =
            2.0 * (pq * pqr.z * (qr + pr + pq) - weighted.x * qr * (pqr.y + pqr.z) -
                   weighted.y * pr * (pqr.x + pqr.z) - weighted.z * pq * (pqr.x + pqr.y));
        t -= s / ds;
    }
    const dvec3 closest = (axes2 * p + t * center) / (dvec3(t) + axes2);
    const double distance = glm::length(closest - p);
    return inside ? distance : -distance;
}

double eval_d_torus_x(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_distance(d.x, d.y, d.z, args[2].real, args[3].real);
}

double eval_d_torus_y(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_distance(d.y, d.x, d.z, args[2].real, args[3].real);
}

double eval_d_torus_z(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_distance(d.z, d.x, d.y, args[2].real, args[3].real);
}

double eval_d_uni(Args args, EvalStatus&) {
    return sardef_union(args[0].real, args[1].real, args[2].real, args[3].real);
}

double eval_d_int(Args args, EvalStatus&) {
    return sardef_intersection(args[0].real, args[1].real, args[2].real, args[3].real);
}

double eval_d_sub(Args args, EvalStatus&) {
    return sardef_intersection(args[0].real, -args[1].real, args[2].real, args[3].real);
}

double eval_d_blend_uni(Args args, EvalStatus&) {
    return library::blend_union(args[0].real, args[1].real, args[2].real);
}

double eval_d_blend_int(Args args, EvalStatus&) {
    return library::blend_intersection(args[0].real, args[1].real, args[2].real);
}

/// hfSawtooth(t, n, a, f): 0 for n <= 1 (n truncated toward 0), else
/// (2/(a pi)) (1/2 - sum_{i=1}^{n-1} sin(2 pi i f t)/i). Fails for more than k_loop_cap terms
/// and for a = 0.
double eval_sawtooth(Args args, EvalStatus& status) {
    const double t = args[0].real;
    const double n = std::trunc(args[1].real);
    const double a = args[2].real;
    const double f = args[3].real;
    if (n <= 1.0) {
        return 0.0;
    }
    if (!(n <= k_loop_cap)) {
        status.fail("hfSawtooth: more than 65000 terms");
        return 0.0;
    }
    if (a == 0.0) {
        status.fail("hfSawtooth: a is zero");
        return 0.0;
    }
    double sum = 0.5;
    for (int i = 1; i < static_cast<int>(n); ++i) {
        sum -= std::sin(2.0 * k_pi * i * f * t) / i;
    }
    return sum * (2.0 / (a * k_pi));
}

// Interval forms (docs/interval.md). Twins: glsl/library/iv_d_*.glsl and iv_sawtooth.glsl,
// shared pieces in iv_distance.glsl. The cones and tori are natural interval extensions of their
// formulas (the box's coordinates each appear once); hfDCylinder and hfDEllipsoid are distances
// (1-Lipschitz), bounded by the value at the box's centre plus or minus its half-diagonal. The
// SARDEF operations and stripe blends take the hull of their branches (sardef_interval.cpp).

using library::interval_point;
using library::IntervalArgs;
using library::IntervalVec3;
using library::relative_position;

Interval iv_cone_distance(Interval axial, Interval u, Interval v, Interval r) {
    IntervalStatus unused;
    const Interval tau = iv::increasing(r, [](double t) { return std::atan(t); });
    const Interval radial = iv::sqrt(iv::add(iv::square(u), iv::square(v)), unused);
    return iv::neg(iv::sub(iv::mul(radial, iv::cos(tau)), iv::mul(iv::abs(axial), iv::sin(tau))));
}

Interval iv_torus_distance(Interval axial, Interval u, Interval v, Interval ring, Interval tube) {
    IntervalStatus unused;
    const Interval radial = iv::sub(iv::sqrt(iv::add(iv::square(u), iv::square(v)), unused), ring);
    return iv::neg(iv::sub(iv::sqrt(iv::add(iv::square(radial), iv::square(axial)), unused), tube));
}

/// The box of the point array (argument 0) and the other arguments as numbers, for the forms
/// that evaluate the point form at the box's centre; false when an argument other than the
/// point array is not a single number.
struct CentreCall {
    double x[3];
    std::vector<double> storage;
    std::vector<ArgValue> args;
    double half_diagonal = 0.0;
};

bool centre_call(IntervalArgs args, CentreCall& call) {
    const IntervalVec3 p = interval_point(args[0]);
    call.x[0] = 0.5 * (p.x.lo + p.x.hi);
    call.x[1] = 0.5 * (p.y.lo + p.y.hi);
    call.x[2] = 0.5 * (p.z.lo + p.z.hi);
    call.half_diagonal =
        0.5 * glm::length(dvec3(p.x.hi - p.x.lo, p.y.hi - p.y.lo, p.z.hi - p.z.lo));
    std::size_t total = 0;
    for (std::size_t k = 1; k < args.size(); ++k) {
        total += static_cast<std::size_t>(args[k].length);
    }
    call.storage.resize(total);
    call.args.assign(args.size(), ArgValue{});
    call.args[0] = {0.0, call.x, 3};
    std::size_t next = 0;
    for (std::size_t k = 1; k < args.size(); ++k) {
        if (args[k].data == nullptr) {
            if (!iv::is_point(args[k].real)) {
                return false;
            }
            call.args[k].real = args[k].real.lo;
            continue;
        }
        call.args[k] = {0.0, call.storage.data() + next, args[k].length};
        for (int i = 0; i < args[k].length; ++i) {
            if (!iv::is_point(args[k].data[i])) {
                return false;
            }
            call.storage[next++] = args[k].data[i].lo;
        }
    }
    return std::isfinite(call.half_diagonal);
}

/// The value at the box's centre plus or minus the half-diagonal, for a 1-Lipschitz point form;
/// widened (away from the centre) by the rounding of the point form at scale `magnitude`. Where
/// the point form is not known to be a distance (`is_distance` false), a box of more than one
/// point is unknown.
Interval lipschitz_form(IntervalArgs args, CpuImpl point_form, IntervalStatus& status,
                        double magnitude, bool is_distance = true) {
    CentreCall call;
    if (!centre_call(args, call)) {
        status.give_up();
        return k_unknown_interval;
    }
    EvalStatus point_status;
    const double centre = point_form(call.args, point_status);
    if (call.half_diagonal == 0.0) {
        if (point_status.failed()) {
            status.fail(point_status.error);
        }
        return iv::point(centre);
    }
    if (point_status.failed() || !std::isfinite(centre) || !is_distance) {
        return k_unknown_interval;
    }
    return iv::widen({centre - call.half_diagonal, centre + call.half_diagonal},
                     1024.0 * (std::abs(centre) + call.half_diagonal + magnitude));
}

Interval iv_d_cone_x(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_cone_distance(d.x, d.y, d.z, args[2].real);
}

Interval iv_d_cone_y(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_cone_distance(d.y, d.x, d.z, args[2].real);
}

Interval iv_d_cone_z(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_cone_distance(d.z, d.x, d.y, args[2].real);
}

Interval iv_d_cylinder(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 axis = interval_point(args[2]);
    if (iv::is_point(axis.x) && iv::is_point(axis.y) && iv::is_point(axis.z) && axis.x.lo == 0.0 &&
        axis.y.lo == 0.0 && axis.z.lo == 0.0) {
        status.fail("hfDCylinder: axis of zero length");
        return iv::point(0.0);
    }
    return lipschitz_form(args, eval_d_cylinder, status, std::abs(args[3].real.lo));
}

/// The reference's Newton iteration stops once |s| < 1e-6, where s = prod (t + a_i^2)^2 g(t)
/// and g's root gives the closest point. With every half-axis at least 1 the factors are at
/// least 1 on the iterates outside (t >= 0), so there |g| < 1e-6 and the value is the distance
/// within the widening: the Lipschitz form holds. A smaller axis can stop the iteration far from
/// the root (s scales with the 12th power of the size; a 0.25 by 0.32 ellipsoid's Lipschitz
/// bound missed 81 of 90,000 pixels of the hit-mask test), but never on the wrong side of it,
/// which bounds the value by where the point is (ellipsoid_reach_bound), for any size.
///
/// Outside (sum (d_i / a_i)^2 >= 1) the iteration starts at t0 = max(a) |d|, where g >= 0, so
/// t0 >= t*, g's root. With u_i = t + a_i^2 > 0 and v_i = w_i / u_i^2 (sum v_i <= 1 for t >= t*),
/// s''/prod u_i^2 = (4 (sum 1/u)^2 - 2 sum 1/u^2)(1 - sum v) + 8 (sum 1/u)(sum v/u) - 6 sum v/u^2,
/// each part >= 0, and s' > 0: s is increasing and convex on [t*, inf), so every Newton iterate
/// stays in [t*, t0] whenever the iteration stops. The value is -|q(t) - p| with
/// (q(t) - p)_i = -d_i t / (t + a_i^2), whose magnitude grows with t, so it lies in
/// [-|d|, -dist(p, E)], and dist(p, E) >= |d| - max(a). Inside, the iteration runs from 0 down
/// to t* in (-min(a)^2, 0] on the same convex stretch, and the value lies in [0, dist(p, E)],
/// at most min(a).
Interval ellipsoid_reach_bound(const IntervalVec3& d, double a, double b, double c) {
    IntervalStatus unused;
    const Interval ratio = iv::add(iv::add(iv::mul(iv::square(d.x), iv::point(1.0 / (a * a))),
                                           iv::mul(iv::square(d.y), iv::point(1.0 / (b * b)))),
                                   iv::mul(iv::square(d.z), iv::point(1.0 / (c * c))));
    const Interval reach = iv::sqrt(library::sum_of_squares(d), unused);
    const double largest = std::max({a, b, c});
    const double smallest = std::min({a, b, c});
    // The float twin's iterates may step past t* by rounding: a margin of 2^-10 |d|.
    const double margin = 0x1p-10 * reach.hi + 1e-6;
    const Interval outside{-reach.hi, std::min(0.0, -(reach.lo - largest) + margin)};
    const Interval inside{0.0, smallest};
    if (ratio.lo >= 1.0) {
        return iv::widen(outside);
    }
    if (ratio.hi < 1.0) {
        return iv::widen(inside);
    }
    return iv::widen(iv::hull(outside, inside));
}

Interval iv_d_ellipsoid(IntervalArgs args, IntervalStatus& status) {
    const double a = std::abs(args[2].real.lo);
    const double b = std::abs(args[3].real.lo);
    const double c = std::abs(args[4].real.lo);
    const IntervalVec3 centre = interval_point(args[1]);
    const bool single_numbers = iv::is_point(args[2].real) && iv::is_point(args[3].real) &&
                                iv::is_point(args[4].real) && iv::is_point(centre.x) &&
                                iv::is_point(centre.y) && iv::is_point(centre.z);
    if (!single_numbers || std::min({a, b, c}) < k_eps) {
        return lipschitz_form(args, eval_d_ellipsoid, status, std::max({a, b, c}),
                              std::min({a, b, c}) >= 1.0);
    }
    const IntervalVec3 d = relative_position(args);
    const bool at_a_point = iv::is_point(d.x) && iv::is_point(d.y) && iv::is_point(d.z);
    if (at_a_point) {
        return lipschitz_form(args, eval_d_ellipsoid, status, std::max({a, b, c}));
    }
    const Interval reach = ellipsoid_reach_bound(d, a, b, c);
    if (std::min({a, b, c}) < 1.0) {
        return reach;
    }
    const Interval lipschitz = lipschitz_form(args, eval_d_ellipsoid, status, std::max({a, b, c}));
    const Interval both{std::max(lipschitz.lo, reach.lo), std::min(lipschitz.hi, reach.hi)};
    return both.lo <= both.hi ? both : reach;
}

Interval iv_d_torus_x(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_torus_distance(d.x, d.y, d.z, args[2].real, args[3].real);
}

Interval iv_d_torus_y(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_torus_distance(d.y, d.x, d.z, args[2].real, args[3].real);
}

Interval iv_d_torus_z(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_torus_distance(d.z, d.x, d.y, args[2].real, args[3].real);
}

/// The SARDEF operations and stripe blends: the hull of the branches a box can take
/// (sardef_interval.cpp); r and alpha must be single numbers.
bool blend_constants(IntervalArgs args, std::size_t count, IntervalStatus& status) {
    for (std::size_t k = 2; k < count; ++k) {
        if (!iv::is_point(args[k].real)) {
            status.give_up();
            return false;
        }
    }
    return true;
}

Interval iv_d_uni(IntervalArgs args, IntervalStatus& status) {
    if (!blend_constants(args, 4, status)) {
        return k_unknown_interval;
    }
    return library::iv_sardef_union(args[0].real, args[1].real, args[2].real.lo, args[3].real.lo,
                                    status);
}

Interval iv_d_int(IntervalArgs args, IntervalStatus& status) {
    if (!blend_constants(args, 4, status)) {
        return k_unknown_interval;
    }
    return library::iv_sardef_intersection(args[0].real, args[1].real, args[2].real.lo,
                                           args[3].real.lo, status);
}

Interval iv_d_sub(IntervalArgs args, IntervalStatus& status) {
    if (!blend_constants(args, 4, status)) {
        return k_unknown_interval;
    }
    return library::iv_sardef_intersection(args[0].real, iv::neg(args[1].real), args[2].real.lo,
                                           args[3].real.lo, status);
}

Interval iv_d_blend_uni(IntervalArgs args, IntervalStatus& status) {
    if (!blend_constants(args, 3, status)) {
        return k_unknown_interval;
    }
    return library::iv_blend_union(args[0].real, args[1].real, args[2].real.lo, status);
}

Interval iv_d_blend_int(IntervalArgs args, IntervalStatus& status) {
    if (!blend_constants(args, 3, status)) {
        return k_unknown_interval;
    }
    return library::iv_blend_intersection(args[0].real, args[1].real, args[2].real.lo, status);
}

/// The sum of its terms over the interval t (n, a, f single numbers).
Interval iv_sawtooth(IntervalArgs args, IntervalStatus& status) {
    const Interval t = args[0].real;
    if (!iv::is_point(args[1].real) || !iv::is_point(args[2].real) || !iv::is_point(args[3].real)) {
        status.give_up();
        return k_unknown_interval;
    }
    const double n = std::trunc(args[1].real.lo);
    const double a = args[2].real.lo;
    const Interval f = args[3].real;
    if (n <= 1.0) {
        return iv::point(0.0);
    }
    if (!(n <= k_loop_cap)) {
        status.fail("hfSawtooth: more than 65000 terms");
        return iv::point(0.0);
    }
    if (a == 0.0) {
        status.fail("hfSawtooth: a is zero");
        return iv::point(0.0);
    }
    Interval sum = iv::point(0.5);
    for (int i = 1; i < static_cast<int>(n); ++i) {
        const Interval angle = iv::mul(iv::mul(iv::point(2.0 * k_pi * i), f), t);
        sum = iv::sub(sum, iv::divide(iv::sin(angle), iv::point(i), status));
    }
    return iv::mul(sum, iv::point(2.0 / (a * k_pi)));
}

constexpr ParamSpec k_cone[] = {k_point, k_center, k_real};
constexpr ParamSpec k_cylinder[] = {k_point, k_center, k_center, k_real};
constexpr ParamSpec k_ellipsoid[] = {k_point, k_center, k_real, k_real, k_real};
constexpr ParamSpec k_torus[] = {k_point, k_center, k_real, k_real};
constexpr ParamSpec k_three[] = {k_real, k_real, k_real};
constexpr ParamSpec k_four[] = {k_real, k_real, k_real, k_real};

constexpr BuiltinGroup k_group = BuiltinGroup::Distance;
constexpr std::string_view k_shapes = "point.glsl,distance_shapes.glsl";
constexpr std::string_view k_iv_lipschitz = "iv_conv.glsl,iv_distance.glsl";
constexpr std::string_view k_iv_sardef = "sardef.glsl,iv_sardef.glsl";

constexpr Builtin k_rows[] = {
    {"hfdconex", "hfDConeX", k_group, k_cone, eval_d_cone_x, "hf_dconex", "d_cone_x.glsl", k_shapes,
     iv_d_cone_x, "iv_d_cone_x.glsl", "iv_distance.glsl"},
    {"hfdconey", "hfDConeY", k_group, k_cone, eval_d_cone_y, "hf_dconey", "d_cone_y.glsl", k_shapes,
     iv_d_cone_y, "iv_d_cone_y.glsl", "iv_distance.glsl"},
    {"hfdconez", "hfDConeZ", k_group, k_cone, eval_d_cone_z, "hf_dconez", "d_cone_z.glsl", k_shapes,
     iv_d_cone_z, "iv_d_cone_z.glsl", "iv_distance.glsl"},
    {"hfdcylinder", "hfDCylinder", k_group, k_cylinder, eval_d_cylinder, "hf_dcylinder",
     "d_cylinder.glsl", "point.glsl", iv_d_cylinder, "iv_d_cylinder.glsl", k_iv_lipschitz},
    {"hfdellipsoid", "hfDEllipsoid", k_group, k_ellipsoid, eval_d_ellipsoid, "hf_dellipsoid",
     "d_ellipsoid.glsl", "point.glsl", iv_d_ellipsoid, "iv_d_ellipsoid.glsl", k_iv_lipschitz},
    {"hfdtorusx", "hfDTorusX", k_group, k_torus, eval_d_torus_x, "hf_dtorusx", "d_torus_x.glsl",
     k_shapes, iv_d_torus_x, "iv_d_torus_x.glsl", "iv_distance.glsl"},
    {"hfdtorusy", "hfDTorusY", k_group, k_torus, eval_d_torus_y, "hf_dtorusy", "d_torus_y.glsl",
     k_shapes, iv_d_torus_y, "iv_d_torus_y.glsl", "iv_distance.glsl"},
    {"hfdtorusz", "hfDTorusZ", k_group, k_torus, eval_d_torus_z, "hf_dtorusz", "d_torus_z.glsl",
     k_shapes, iv_d_torus_z, "iv_d_torus_z.glsl", "iv_distance.glsl"},
    {"hfduni", "hfDUni", k_group, k_four, eval_d_uni, "hf_duni", "d_uni.glsl", "sardef.glsl",
     iv_d_uni, "iv_d_uni.glsl", k_iv_sardef},
    {"hfdint", "hfDInt", k_group, k_four, eval_d_int, "hf_dint", "d_int.glsl", "sardef.glsl",
     iv_d_int, "iv_d_int.glsl", k_iv_sardef},
    {"hfdsub", "hfDSub", k_group, k_four, eval_d_sub, "hf_dsub", "d_sub.glsl", "sardef.glsl",
     iv_d_sub, "iv_d_sub.glsl", k_iv_sardef},
    {"hfdblenduni", "hfDBlendUni", k_group, k_three, eval_d_blend_uni, "hf_dblenduni",
     "d_blend_uni.glsl", "sardef.glsl", iv_d_blend_uni, "iv_d_blend_uni.glsl", k_iv_sardef},
    {"hfdblendint", "hfDBlendInt", k_group, k_three, eval_d_blend_int, "hf_dblendint",
     "d_blend_int.glsl", "sardef.glsl", iv_d_blend_int, "iv_d_blend_int.glsl", k_iv_sardef},
    {"hfsawtooth", "hfSawtooth", k_group, k_four, eval_sawtooth, "hf_sawtooth", "sawtooth.glsl", "",
     iv_sawtooth, "iv_sawtooth.glsl", ""},
};

} // namespace

std::span<const Builtin> distance_builtins() { return k_rows; }

} // namespace hf
