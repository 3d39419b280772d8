// LIBRARY.md section 2: primitives. Twins: glsl/library/<family>.glsl (file named in each row),
// shared pieces in glsl/library/point.glsl, axis_shapes.glsl and bernstein.glsl.

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"

namespace hf {
namespace {

using glm::dvec3;
using library::Args;
using library::k_center;
using library::k_n_at_least;
using library::k_n_elements;
using library::k_point;
using library::k_real;
using library::point;

// Shared formulas of the axis-aligned families (twin: axis_shapes.glsl). `axial` is the
// coordinate along the axis, `u` and `v` the two others, all relative to the centre.

double cylinder_value(double u, double v, double r) { return r * r - u * u - v * v; }

double ell_cyl_value(double u, double v, double a, double b) {
    if (std::abs(a) < k_eps || std::abs(b) < k_eps) {
        return k_sentinel;
    }
    const double su = u / a;
    const double sv = v / b;
    return 1.0 - su * su - sv * sv;
}

double ell_cone_value(double axial, double u, double v, double a, double b, EvalStatus& status) {
    const double su = ops::divide(u, a, status);
    const double sv = ops::divide(v, b, status);
    return axial * axial - su * su - sv * sv;
}

double torus_value(double axial, double u, double v, double ring, double tube) {
    return tube * tube - axial * axial - u * u - v * v - ring * ring +
           2.0 * ring * std::sqrt(u * u + v * v);
}

double eval_sphere(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    const double r = args[2].real;
    return r * r - glm::dot(d, d);
}

double eval_ellipsoid(Args args, EvalStatus&) {
    const double a = args[2].real;
    const double b = args[3].real;
    const double c = args[4].real;
    if (std::abs(a) < k_eps || std::abs(b) < k_eps || std::abs(c) < k_eps) {
        return k_sentinel;
    }
    const dvec3 s = (point(args[0]) - point(args[1])) / dvec3(a, b, c);
    return 1.0 - glm::dot(s, s);
}

double eval_cylinder_x(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cylinder_value(d.y, d.z, args[2].real);
}

double eval_cylinder_y(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cylinder_value(d.x, d.z, args[2].real);
}

double eval_cylinder_z(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return cylinder_value(d.x, d.y, args[2].real);
}

double eval_ell_cyl_x(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cyl_value(d.y, d.z, args[2].real, args[3].real);
}

double eval_ell_cyl_y(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cyl_value(d.x, d.z, args[2].real, args[3].real);
}

double eval_ell_cyl_z(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cyl_value(d.x, d.y, args[2].real, args[3].real);
}

double eval_cone_x(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    const double r = args[2].real;
    return ell_cone_value(d.x, d.y, d.z, r, r, status);
}

double eval_cone_y(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    const double r = args[2].real;
    return ell_cone_value(d.y, d.x, d.z, r, r, status);
}

double eval_cone_z(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    const double r = args[2].real;
    return ell_cone_value(d.z, d.x, d.y, r, r, status);
}

double eval_ell_cone_x(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cone_value(d.x, d.y, d.z, args[2].real, args[3].real, status);
}

double eval_ell_cone_y(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cone_value(d.y, d.x, d.z, args[2].real, args[3].real, status);
}

double eval_ell_cone_z(Args args, EvalStatus& status) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return ell_cone_value(d.z, d.x, d.y, args[2].real, args[3].real, status);
}

double eval_torus_x(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_value(d.x, d.y, d.z, args[2].real, args[3].real);
}

double eval_torus_y(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_value(d.y, d.x, d.z, args[2].real, args[3].real);
}

double eval_torus_z(Args args, EvalStatus&) {
    const dvec3 d = point(args[0]) - point(args[1]);
    return torus_value(d.z, d.x, d.y, args[2].real, args[3].real);
}

/// `vertex` is the minimum corner; negative edge lengths give the sentinel.
double eval_block(Args args, EvalStatus&) {
    const dvec3 edges(args[2].real, args[3].real, args[4].real);
    if (edges.x < 0.0 || edges.y < 0.0 || edges.z < 0.0) {
        return k_sentinel;
    }
    const dvec3 p = point(args[0]);
    const dvec3 vertex = point(args[1]);
    const dvec3 t = (p - vertex) * (vertex + edges - p);
    return ops::set_intersection(ops::set_intersection(t.x, t.y), t.z);
}

/// 1 - (u + v)^(s2/s1) - w with u = |d1/a|^(2/s2), v = |d2/b|^(2/s2), w = |d3/c|^(2/s1), from
/// the scaled distances s = |d / (a, b, c)|. The first power is computed as
/// m^(2/s1) (1 + (min/m)^(2/s2))^(s2/s1), m = max(s.x, s.y): the same value, but u and v cannot
/// overflow a float for small s2 (the GLSL twin).
double superell_value(dvec3 s, double s1, double s2) {
    const double big = std::max(s.x, s.y);
    const double xy =
        big == 0.0 ? 0.0
                   : std::pow(big, 2.0 / s1) *
                         std::pow(1.0 + std::pow(std::min(s.x, s.y) / big, 2.0 / s2), s2 / s1);
    const double w = std::pow(s.z, 2.0 / s1);
    return 1.0 - xy - w;
}

double eval_superell(Args args, EvalStatus&) {
    const double a = args[2].real;
    const double b = args[3].real;
    const double c = args[4].real;
    const double s1 = args[5].real;
    const double s2 = args[6].real;
    if (std::abs(a) < k_eps || std::abs(b) < k_eps || std::abs(c) < k_eps || std::abs(s1) < k_eps ||
        std::abs(s2) < k_eps) {
        return k_sentinel;
    }
    // fabs, as the reference: glm::abs keeps the sign of -0, and pow(-0, e < 0) is -inf.
    const dvec3 scaled = (point(args[0]) - point(args[1])) / dvec3(a, b, c);
    return superell_value({std::fabs(scaled.x), std::fabs(scaled.y), std::fabs(scaled.z)}, s1, s2);
}

/// Centre i of an N-element primitive: (x0[i], y0[i], z0[i]).
dvec3 element_center(Args args, int i) {
    return {args[1].data[i], args[2].data[i], args[3].data[i]};
}

double eval_blobby(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const double* a = args[4].data;
    const double* b = args[5].data;
    double sum = 0.0;
    for (int i = 0; i < args[1].length; ++i) {
        const dvec3 d = p - element_center(args, i);
        sum += b[i] * std::exp(-a[i] * glm::dot(d, d));
    }
    return sum - args[6].real;
}

/// The metaball kernel at distance r of an element of radius d > 0, times b.
double metaball_term(double r, double b, double d) {
    const double rd = r / d;
    if (r <= d / 3.0) {
        return b * (1.0 - 3.0 * rd * rd);
    }
    if (r < d) {
        return 1.5 * b * (1.0 - rd) * (1.0 - rd);
    }
    return 0.0;
}

double eval_metaball(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const double* b = args[4].data;
    const double* d = args[5].data;
    double sum = 0.0;
    for (int i = 0; i < args[1].length; ++i) {
        if (d[i] > 0.0) {
            sum += metaball_term(glm::length(p - element_center(args, i)), b[i], d[i]);
        }
    }
    return sum - args[6].real;
}

/// The soft-object kernel at squared distance r2 of an element of radius d > 0.
double soft_term(double r2, double d) {
    if (!(std::sqrt(r2) <= d)) {
        return 0.0;
    }
    const double d2 = d * d;
    const double q = r2 / d2;
    return 1.0 - 22.0 * q / 9.0 + 17.0 * q * q / 9.0 - 4.0 * q * q * q / 9.0;
}

/// An element with d = 0 contributes nothing (the reference divides 0 by 0 at its centre).
double eval_soft(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const double* d = args[4].data;
    double sum = 0.0;
    for (int i = 0; i < args[1].length; ++i) {
        if (d[i] > 0.0) {
            const dvec3 delta = p - element_center(args, i);
            sum += soft_term(glm::dot(delta, delta), d[i]);
        }
    }
    return sum - args[5].real;
}

/// Gardner's solid noise at the raw point (no centre).
double eval_noise_g(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const double amp = args[1].real;
    const double freq = args[2].real;
    const double phase = args[3].real;
    const dvec3 s = glm::sin(freq * p);
    const double amp2 = amp / 1.17;
    const double gx = amp * s.x + amp2 * std::sin(freq * p.x / 1.35 + phase * s.z);
    const double gy = amp * s.y + amp2 * std::sin(freq * p.y / 1.35 + phase * s.x);
    const double gz = amp * s.z + amp2 * std::sin(freq * p.z / 1.35 + phase * s.y);
    return gx * gy * gz;
}

/// C(deg, i) (1 - t)^(deg - i) t^i for whole 0 <= i <= deg, without pow: t may lie outside
/// [0, 1]. Twin: bernstein.glsl.
double bernstein(int i, int deg, double t) {
    double value = 1.0;
    for (int q = 1; q <= i; ++q) {
        value *= static_cast<double>(deg - i + q) / q * t;
    }
    for (int q = 0; q < deg - i; ++q) {
        value *= 1.0 - t;
    }
    return value;
}

/// l, m, n are the numbers of control values per axis (truncated toward 0); w must hold l*m*n.
double eval_bezier_volume(Args args, EvalStatus& status) {
    const double* bbox = args[4].data;
    const double* w = args[5].data;
    const int w_length = args[5].length;
    const double l = args[1].real;
    const double m = args[2].real;
    const double n = args[3].real;
    const double count_l = l >= 1.0 ? std::trunc(l) : 0.0;
    const double count_m = m >= 1.0 ? std::trunc(m) : 0.0;
    const double count_n = n >= 1.0 ? std::trunc(n) : 0.0;
    if (count_l * count_m * count_n > w_length) {
        status.fail("hfBezierVolume: weights array shorter than l*m*n");
        return 0.0;
    }
    const int size_l = static_cast<int>(std::min(count_l, static_cast<double>(w_length)));
    const int size_m = static_cast<int>(std::min(count_m, static_cast<double>(w_length)));
    const int size_n = static_cast<int>(std::min(count_n, static_cast<double>(w_length)));
    const dvec3 p = point(args[0]);
    const double u = ops::divide(p.x - bbox[0], bbox[3] - bbox[0], status);
    const double v = ops::divide(p.y - bbox[1], bbox[4] - bbox[1], status);
    const double t = ops::divide(p.z - bbox[2], bbox[5] - bbox[2], status);
    double value = 0.0;
    for (int i = 0; i < size_l; ++i) {
        const double bu = bernstein(i, size_l - 1, u);
        for (int j = 0; j < size_m; ++j) {
            const double bt = bernstein(j, size_m - 1, t);
            const int row = (i * size_m + j) * size_n;
            for (int k = 0; k < size_n; ++k) {
                value += bu * bt * bernstein(k, size_n - 1, v) * w[row + k];
            }
        }
    }
    const double cx = (bbox[3] - p.x) * (p.x - bbox[0]);
    const double cy = (bbox[4] - p.y) * (p.y - bbox[1]);
    const double cz = (bbox[5] - p.z) * (p.z - bbox[2]);
    const double cube = ops::set_intersection(ops::set_intersection(cx, cy), cz);
    return ops::set_intersection(cube, value);
}

// Interval forms (docs/interval.md). Twins: glsl/library/iv_<family>.glsl. Squares of the
// box's coordinates are tight (one variable each), so the quadrics are exact up to rounding.

using library::interval_point;
using library::IntervalArgs;
using library::IntervalVec3;
using library::relative_position;
using library::sum_of_squares;

/// Whether |v| < EPS: 1 for every value of `a`, 0 for none, -1 for some.
int below_eps(Interval a) {
    if (a.lo > -k_eps && a.hi < k_eps) {
        return 1;
    }
    return (a.lo >= k_eps || a.hi <= -k_eps) ? 0 : -1;
}

/// Combines sentinel tests: 1 when some test holds for every value, 0 when none holds for any,
/// -1 otherwise (then the form gives up).
int any_sentinel(std::initializer_list<int> tests) {
    int result = 0;
    for (const int test : tests) {
        if (test == 1) {
            return 1;
        }
        if (test < 0) {
            result = -1;
        }
    }
    return result;
}

/// Gives the sentinel, gives up, or lets the formula run (returns false), by `any_sentinel`.
bool sentinel_decided(int sentinel, Interval& out, IntervalStatus& status) {
    if (sentinel == 1) {
        out = iv::point(k_sentinel);
        return true;
    }
    if (sentinel < 0) {
        status.give_up();
        out = k_unknown_interval;
        return true;
    }
    return false;
}

Interval iv_sphere(IntervalArgs args, IntervalStatus&) {
    return iv::sub(iv::square(args[2].real), sum_of_squares(relative_position(args)));
}

Interval iv_ellipsoid(IntervalArgs args, IntervalStatus& status) {
    const Interval a = args[2].real;
    const Interval b = args[3].real;
    const Interval c = args[4].real;
    Interval out{};
    if (sentinel_decided(any_sentinel({below_eps(a), below_eps(b), below_eps(c)}), out, status)) {
        return out;
    }
    const IntervalVec3 d = relative_position(args);
    const IntervalVec3 scaled{iv::divide(d.x, a, status), iv::divide(d.y, b, status),
                              iv::divide(d.z, c, status)};
    return iv::sub(iv::point(1.0), sum_of_squares(scaled));
}

Interval iv_cylinder(Interval u, Interval v, Interval r) {
    return iv::sub(iv::sub(iv::square(r), iv::square(u)), iv::square(v));
}

Interval iv_cylinder_x(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_cylinder(d.y, d.z, args[2].real);
}

Interval iv_cylinder_y(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_cylinder(d.x, d.z, args[2].real);
}

Interval iv_cylinder_z(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_cylinder(d.x, d.y, args[2].real);
}

Interval iv_ell_cyl(Interval u, Interval v, Interval a, Interval b, IntervalStatus& status) {
    Interval out{};
    if (sentinel_decided(any_sentinel({below_eps(a), below_eps(b)}), out, status)) {
        return out;
    }
    const Interval su = iv::divide(u, a, status);
    const Interval sv = iv::divide(v, b, status);
    return iv::sub(iv::sub(iv::point(1.0), iv::square(su)), iv::square(sv));
}

Interval iv_ell_cyl_x(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cyl(d.y, d.z, args[2].real, args[3].real, status);
}

Interval iv_ell_cyl_y(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cyl(d.x, d.z, args[2].real, args[3].real, status);
}

Interval iv_ell_cyl_z(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cyl(d.x, d.y, args[2].real, args[3].real, status);
}

Interval iv_ell_cone(Interval axial, Interval u, Interval v, Interval a, Interval b,
                     IntervalStatus& status) {
    const Interval su = iv::divide(u, a, status);
    const Interval sv = iv::divide(v, b, status);
    return iv::sub(iv::sub(iv::square(axial), iv::square(su)), iv::square(sv));
}

Interval iv_cone_x(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cone(d.x, d.y, d.z, args[2].real, args[2].real, status);
}

Interval iv_cone_y(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cone(d.y, d.x, d.z, args[2].real, args[2].real, status);
}

Interval iv_cone_z(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cone(d.z, d.x, d.y, args[2].real, args[2].real, status);
}

Interval iv_ell_cone_x(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cone(d.x, d.y, d.z, args[2].real, args[3].real, status);
}

Interval iv_ell_cone_y(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cone(d.y, d.x, d.z, args[2].real, args[3].real, status);
}

Interval iv_ell_cone_z(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 d = relative_position(args);
    return iv_ell_cone(d.z, d.x, d.y, args[2].real, args[3].real, status);
}

/// tube^2 - axial^2 - (rho - ring)^2 with rho = sqrt(u^2 + v^2): the point formula regrouped,
/// so rho appears once. Widened by the magnitude of the point formula's terms, which it loses
/// to cancellation.
Interval iv_torus(Interval axial, Interval u, Interval v, Interval ring, Interval tube) {
    IntervalStatus unused;
    const Interval rho2 = iv::add(iv::square(u), iv::square(v));
    const Interval rho = iv::sqrt(rho2, unused);
    const Interval r =
        iv::sub(iv::sub(iv::square(tube), iv::square(axial)), iv::square(iv::sub(rho, ring)));
    const double ring_max = std::max(std::abs(ring.lo), std::abs(ring.hi));
    const double magnitude = std::max(std::abs(tube.lo), std::abs(tube.hi)) *
                                 std::max(std::abs(tube.lo), std::abs(tube.hi)) +
                             iv::square(axial).hi + rho2.hi + ring_max * ring_max +
                             2.0 * ring_max * rho.hi;
    return iv::widen(r, 4.0 * magnitude);
}

Interval iv_torus_x(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_torus(d.x, d.y, d.z, args[2].real, args[3].real);
}

Interval iv_torus_y(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_torus(d.y, d.x, d.z, args[2].real, args[3].real);
}

Interval iv_torus_z(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 d = relative_position(args);
    return iv_torus(d.z, d.x, d.y, args[2].real, args[3].real);
}

/// (p - lo) * (hi - p) over p in `p`: a concave parabola with its top at (lo + hi) / 2, exact
/// for single numbers lo and `hi_bound`, the product of intervals otherwise.
Interval iv_slab(Interval p, Interval lo, Interval hi_bound) {
    if (!iv::is_point(lo) || !iv::is_point(hi_bound)) {
        return iv::mul(iv::sub(p, lo), iv::sub(hi_bound, p));
    }
    const double l = lo.lo;
    const double h = hi_bound.lo;
    auto f = [&](double x) { return (x - l) * (h - x); };
    Interval r = iv::hull(iv::point(f(p.lo)), iv::point(f(p.hi)));
    const double top = 0.5 * (l + h);
    if (p.lo < top && top < p.hi) {
        r = iv::hull(r, iv::point(f(top)));
    }
    const double magnitude = std::max(std::abs(p.lo - l), std::abs(p.hi - l)) *
                             std::max(std::abs(h - p.lo), std::abs(h - p.hi));
    return iv::widen(r, 4.0 * magnitude);
}

int negative(Interval a) { return a.hi < 0.0 ? 1 : (a.lo >= 0.0 ? 0 : -1); }

Interval iv_block(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 edges{args[2].real, args[3].real, args[4].real};
    Interval out{};
    if (sentinel_decided(any_sentinel({negative(edges.x), negative(edges.y), negative(edges.z)}),
                         out, status)) {
        return out;
    }
    const IntervalVec3 p = interval_point(args[0]);
    const IntervalVec3 vertex = interval_point(args[1]);
    const Interval tx = iv_slab(p.x, vertex.x, iv::add(vertex.x, edges.x));
    const Interval ty = iv_slab(p.y, vertex.y, iv::add(vertex.y, edges.y));
    const Interval tz = iv_slab(p.z, vertex.z, iv::add(vertex.z, edges.z));
    return iv::set_intersection(iv::set_intersection(tx, ty), tz);
}

/// superell_value is decreasing in each scaled distance for s1 > 0 (increasing for s1 < 0):
/// its values at the two extreme corners bound it. Needs single-number shape parameters.
Interval iv_superell(IntervalArgs args, IntervalStatus& status) {
    const Interval a = args[2].real;
    const Interval b = args[3].real;
    const Interval c = args[4].real;
    const Interval s1 = args[5].real;
    const Interval s2 = args[6].real;
    Interval out{};
    if (sentinel_decided(
            any_sentinel({below_eps(a), below_eps(b), below_eps(c), below_eps(s1), below_eps(s2)}),
            out, status)) {
        return out;
    }
    if (!iv::is_point(s1) || !iv::is_point(s2)) {
        status.give_up();
        return k_unknown_interval;
    }
    const IntervalVec3 d = relative_position(args);
    const Interval sx = iv::abs(iv::divide(d.x, a, status));
    const Interval sy = iv::abs(iv::divide(d.y, b, status));
    const Interval sz = iv::abs(iv::divide(d.z, c, status));
    const double near = superell_value({sx.lo, sy.lo, sz.lo}, s1.lo, s2.lo);
    const double far = superell_value({sx.hi, sy.hi, sz.hi}, s1.lo, s2.lo);
    const Interval r = iv::hull(iv::point(near), iv::point(far));
    return iv::widen(r, 4.0 * (1.0 + iv::abs(r).hi));
}

/// Centre i of an N-element primitive, as intervals.
IntervalVec3 interval_element_center(IntervalArgs args, int i) {
    return {args[1].data[i], args[2].data[i], args[3].data[i]};
}

Interval iv_blobby(IntervalArgs args, IntervalStatus&) {
    const IntervalVec3 p = interval_point(args[0]);
    Interval sum = iv::point(0.0);
    for (int i = 0; i < args[1].length; ++i) {
        const Interval r2 = sum_of_squares(library::sub(p, interval_element_center(args, i)));
        const Interval decay = iv::exp(iv::mul(iv::neg(args[4].data[i]), r2));
        sum = iv::add(sum, iv::mul(args[5].data[i], decay));
    }
    return iv::sub(sum, args[6].real);
}

/// Whether d > 0: 1 for every value, 0 for none; gives up (-1) when it differs or d is not a
/// single number (the kernels below need one radius).
int positive_radius(Interval d) {
    if (d.hi <= 0.0) {
        return 0;
    }
    return iv::is_point(d) ? 1 : -1;
}

Interval iv_metaball(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    Interval sum = iv::point(0.0);
    for (int i = 0; i < args[1].length; ++i) {
        const int positive = positive_radius(args[5].data[i]);
        if (positive < 0) {
            status.give_up();
            return k_unknown_interval;
        }
        if (positive == 0) {
            continue;
        }
        const double d = args[5].data[i].lo;
        IntervalStatus unused;
        const Interval r =
            iv::sqrt(sum_of_squares(library::sub(p, interval_element_center(args, i))), unused);
        // The kernel decreases with r (it is continuous at d/3 and d).
        const Interval kernel =
            iv::widen({metaball_term(r.hi, 1.0, d), metaball_term(r.lo, 1.0, d)});
        sum = iv::add(sum, iv::mul(args[4].data[i], kernel));
    }
    return iv::sub(sum, args[6].real);
}

Interval iv_soft(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    Interval sum = iv::point(0.0);
    for (int i = 0; i < args[1].length; ++i) {
        const int positive = positive_radius(args[4].data[i]);
        if (positive < 0) {
            status.give_up();
            return k_unknown_interval;
        }
        if (positive == 0) {
            continue;
        }
        const double d = args[4].data[i].lo;
        const Interval r2 = sum_of_squares(library::sub(p, interval_element_center(args, i)));
        // 1 - 22q/9 + 17q^2/9 - 4q^3/9 decreases on [0, 1] (its derivative is 0 only at q = 1
        // and 11/6) and is 0 at q = 1, where the cut-off is.
        sum =
            iv::add(sum, iv::widen({soft_term(r2.hi, d), soft_term(std::max(r2.lo, 0.0), d)}, 4.0));
    }
    return iv::sub(sum, args[5].real);
}

Interval iv_noise_g(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const Interval amp = args[1].real;
    const Interval freq = args[2].real;
    const Interval phase = args[3].real;
    const Interval sx = iv::sin(iv::mul(freq, p.x));
    const Interval sy = iv::sin(iv::mul(freq, p.y));
    const Interval sz = iv::sin(iv::mul(freq, p.z));
    const Interval amp2 = iv::divide(amp, iv::point(1.17), status);
    auto g = [&](Interval s, Interval coord, Interval other) {
        const Interval angle = iv::add(iv::divide(iv::mul(freq, coord), iv::point(1.35), status),
                                       iv::mul(phase, other));
        return iv::add(iv::mul(amp, s), iv::mul(amp2, iv::sin(angle)));
    };
    const Interval gx = g(sx, p.x, sz);
    const Interval gy = g(sy, p.y, sx);
    const Interval gz = g(sz, p.z, sy);
    return iv::mul(iv::mul(gx, gy), gz);
}

/// t^n for a whole n >= 0 (repeated products, as bernstein()): even powers are squares.
Interval iv_whole_power(Interval t, int n) {
    if (n == 0) {
        return iv::point(1.0);
    }
    Interval r = n % 2 == 0 ? iv::square(t) : t;
    for (int q = n % 2 == 0 ? 2 : 1; q < n; q += 2) {
        r = iv::mul(r, iv::square(t));
    }
    return r;
}

/// bernstein(i, deg, t) over an interval t: C(deg, i) t^i (1 - t)^(deg - i), widened for the
/// point form's other order of roundings.
Interval iv_bernstein(int i, int deg, Interval t) {
    double coefficient = 1.0;
    for (int q = 1; q <= i; ++q) {
        coefficient *= static_cast<double>(deg - i + q) / q;
    }
    const Interval r = iv::mul(iv::mul(iv::point(coefficient), iv_whole_power(t, i)),
                               iv_whole_power(iv::sub(iv::point(1.0), t), deg - i));
    return iv::widen(r, 8.0 * (deg + 1) * iv::abs(r).hi);
}

/// The most control values along one axis for which hfBezierVolume's interval form keeps the
/// Bernstein bases and adds the mean-value form (iv_bezier_volume.glsl's arrays).
constexpr int k_bezier_cached_size = 16;

/// B_i^{size - 1}(t) for i < size (size <= k_bezier_cached_size).
std::array<Interval, k_bezier_cached_size> iv_bernstein_bases(int size, Interval t) {
    std::array<Interval, k_bezier_cached_size> bases{};
    for (int i = 0; i < size; ++i) {
        bases[static_cast<std::size_t>(i)] = iv_bernstein(i, size - 1, t);
    }
    return bases;
}

/// sum_i bu_i sum_j bt_j sum_k bv_k c(i, j, k) over the counts of the bases given.
template <typename Coefficient>
Interval iv_nested_bernstein_sum(const std::array<Interval, k_bezier_cached_size>& bu, int count_l,
                                 const std::array<Interval, k_bezier_cached_size>& bt, int count_m,
                                 const std::array<Interval, k_bezier_cached_size>& bv, int count_n,
                                 Coefficient c) {
    Interval sum = iv::point(0.0);
    for (int i = 0; i < count_l; ++i) {
        Interval over_j = iv::point(0.0);
        for (int j = 0; j < count_m; ++j) {
            Interval over_k = iv::point(0.0);
            for (int k = 0; k < count_n; ++k) {
                over_k = iv::add(over_k, iv::mul(bv[static_cast<std::size_t>(k)], c(i, j, k)));
            }
            over_j = iv::add(over_j, iv::mul(bt[static_cast<std::size_t>(j)], over_k));
        }
        sum = iv::add(sum, iv::mul(bu[static_cast<std::size_t>(i)], over_j));
    }
    return sum;
}

/// hfBezierVolume over the box of parameters u (along i), t (j), v (k) with at most
/// k_bezier_cached_size control values per axis: the nested Bernstein sums over intervals met
/// with the mean-value form, the sums at the box's centre plus the derivative's sums (the
/// degree times the sums of the differences of neighbouring weights) times the half-widths,
/// whose width shrinks with the box's square where the plain sums, which lose the cancellation
/// of weights of both signs, shrink with its side.
Interval iv_bezier_sums(int size_l, int size_m, int size_n, Interval u, Interval t, Interval v,
                        const Interval* w) {
    auto weight = [&](int i, int j, int k) { return w[(i * size_m + j) * size_n + k]; };
    const auto bu = iv_bernstein_bases(size_l, u);
    const auto bt = iv_bernstein_bases(size_m, t);
    const auto bv = iv_bernstein_bases(size_n, v);
    const Interval value = iv_nested_bernstein_sum(bu, size_l, bt, size_m, bv, size_n, weight);
    if (iv::is_point(u) && iv::is_point(t) && iv::is_point(v)) {
        return value;
    }
    auto centre = [](Interval a) { return iv::point(0.5 * (a.lo + a.hi)); };
    Interval mean = iv_nested_bernstein_sum(iv_bernstein_bases(size_l, centre(u)), size_l,
                                            iv_bernstein_bases(size_m, centre(t)), size_m,
                                            iv_bernstein_bases(size_n, centre(v)), size_n, weight);
    // Each derivative's sum times its degree and the half-width of its parameter.
    auto add_along = [&mean](int size, Interval parameter, Interval derivative_sum) {
        const double half = 0.5 * (parameter.hi - parameter.lo);
        mean =
            iv::add(mean, iv::mul(iv::mul(iv::point(static_cast<double>(size - 1)), derivative_sum),
                                  Interval{-half, half}));
    };
    if (size_l > 1) {
        add_along(size_l, u,
                  iv_nested_bernstein_sum(iv_bernstein_bases(size_l - 1, u), size_l - 1, bt, size_m,
                                          bv, size_n, [&](int i, int j, int k) {
                                              return iv::sub(weight(i + 1, j, k), weight(i, j, k));
                                          }));
    }
    if (size_m > 1) {
        add_along(size_m, t,
                  iv_nested_bernstein_sum(bu, size_l, iv_bernstein_bases(size_m - 1, t), size_m - 1,
                                          bv, size_n, [&](int i, int j, int k) {
                                              return iv::sub(weight(i, j + 1, k), weight(i, j, k));
                                          }));
    }
    if (size_n > 1) {
        add_along(size_n, v,
                  iv_nested_bernstein_sum(bu, size_l, bt, size_m, iv_bernstein_bases(size_n - 1, v),
                                          size_n - 1, [&](int i, int j, int k) {
                                              return iv::sub(weight(i, j, k + 1), weight(i, j, k));
                                          }));
    }
    const Interval both{std::max(value.lo, mean.lo), std::min(value.hi, mean.hi)};
    return std::isfinite(mean.lo) && std::isfinite(mean.hi) && both.lo <= both.hi ? both : value;
}

Interval iv_bezier_volume(IntervalArgs args, IntervalStatus& status) {
    const Interval l = args[1].real;
    const Interval m = args[2].real;
    const Interval n = args[3].real;
    const IntervalArg& bbox_arg = args[4];
    for (int k = 0; k < 6; ++k) {
        if (!iv::is_point(bbox_arg.data[k])) {
            status.give_up();
            return k_unknown_interval;
        }
    }
    if (!iv::is_point(l) || !iv::is_point(m) || !iv::is_point(n)) {
        status.give_up();
        return k_unknown_interval;
    }
    const int w_length = args[5].length;
    const double count_l = l.lo >= 1.0 ? std::trunc(l.lo) : 0.0;
    const double count_m = m.lo >= 1.0 ? std::trunc(m.lo) : 0.0;
    const double count_n = n.lo >= 1.0 ? std::trunc(n.lo) : 0.0;
    if (count_l * count_m * count_n > w_length) {
        status.fail("hfBezierVolume: weights array shorter than l*m*n");
        return iv::point(0.0);
    }
    const int size_l = static_cast<int>(std::min(count_l, static_cast<double>(w_length)));
    const int size_m = static_cast<int>(std::min(count_m, static_cast<double>(w_length)));
    const int size_n = static_cast<int>(std::min(count_n, static_cast<double>(w_length)));
    const IntervalVec3 p = interval_point(args[0]);
    const Interval* bbox = bbox_arg.data;
    const Interval u = iv::divide(iv::sub(p.x, bbox[0]), iv::sub(bbox[3], bbox[0]), status);
    const Interval v = iv::divide(iv::sub(p.y, bbox[1]), iv::sub(bbox[4], bbox[1]), status);
    const Interval t = iv::divide(iv::sub(p.z, bbox[2]), iv::sub(bbox[5], bbox[2]), status);
    const Interval* w = args[5].data;
    Interval value = iv::point(0.0);
    if (size_l <= k_bezier_cached_size && size_m <= k_bezier_cached_size &&
        size_n <= k_bezier_cached_size) {
        value = iv_bezier_sums(size_l, size_m, size_n, u, t, v, w);
    } else {
        for (int i = 0; i < size_l; ++i) {
            const Interval bu = iv_bernstein(i, size_l - 1, u);
            for (int j = 0; j < size_m; ++j) {
                const Interval bt = iv_bernstein(j, size_m - 1, t);
                const int row = (i * size_m + j) * size_n;
                for (int k = 0; k < size_n; ++k) {
                    value = iv::add(
                        value, iv::mul(iv::mul(iv::mul(bu, bt), iv_bernstein(k, size_n - 1, v)),
                                       w[row + k]));
                }
            }
        }
    }
    const Interval cx = iv_slab(p.x, bbox[0], bbox[3]);
    const Interval cy = iv_slab(p.y, bbox[1], bbox[4]);
    const Interval cz = iv_slab(p.z, bbox[2], bbox[5]);
    const Interval cube = iv::set_intersection(iv::set_intersection(cx, cy), cz);
    return iv::set_intersection(cube, value);
}

constexpr ParamSpec k_center_r[] = {k_point, k_center, k_real};
constexpr ParamSpec k_center_rr[] = {k_point, k_center, k_real, k_real};
constexpr ParamSpec k_center_rrr[] = {k_point, k_center, k_real, k_real, k_real};
constexpr ParamSpec k_center_5r[] = {k_point, k_center, k_real, k_real, k_real, k_real, k_real};
constexpr ParamSpec k_elements_5[] = {k_point,      k_n_elements, k_n_at_least, k_n_at_least,
                                      k_n_at_least, k_n_at_least, k_real};
constexpr ParamSpec k_elements_4[] = {k_point,      k_n_elements, k_n_at_least,
                                      k_n_at_least, k_n_at_least, k_real};
constexpr ParamSpec k_noise[] = {k_point, k_real, k_real, k_real};
constexpr ParamSpec k_bezier[] = {k_point,
                                  k_real,
                                  k_real,
                                  k_real,
                                  {ArgKind::Array, {.extra = 6}},
                                  {ArgKind::Array, {.any = true}}};

constexpr BuiltinGroup k_group = BuiltinGroup::Primitive;
constexpr std::string_view k_axis = "point.glsl,axis_shapes.glsl";

constexpr Builtin k_rows[] = {
    {"hfsphere", "hfSphere", k_group, k_center_r, eval_sphere, "hf_sphere", "sphere.glsl",
     "point.glsl", iv_sphere, "iv_sphere.glsl", "iv_shapes.glsl"},
    {"hfellipsoid", "hfEllipsoid", k_group, k_center_rrr, eval_ellipsoid, "hf_ellipsoid",
     "ellipsoid.glsl", "point.glsl", iv_ellipsoid, "iv_ellipsoid.glsl", "iv_shapes.glsl"},
    {"hfcylinderx", "hfCylinderX", k_group, k_center_r, eval_cylinder_x, "hf_cylinderx",
     "cylinder_x.glsl", k_axis, iv_cylinder_x, "iv_cylinder_x.glsl", "iv_shapes.glsl"},
    {"hfcylindery", "hfCylinderY", k_group, k_center_r, eval_cylinder_y, "hf_cylindery",
     "cylinder_y.glsl", k_axis, iv_cylinder_y, "iv_cylinder_y.glsl", "iv_shapes.glsl"},
    {"hfcylinderz", "hfCylinderZ", k_group, k_center_r, eval_cylinder_z, "hf_cylinderz",
     "cylinder_z.glsl", k_axis, iv_cylinder_z, "iv_cylinder_z.glsl", "iv_shapes.glsl"},
    {"hfellcylx", "hfEllCylX", k_group, k_center_rr, eval_ell_cyl_x, "hf_ellcylx", "ell_cyl_x.glsl",
     k_axis, iv_ell_cyl_x, "iv_ell_cyl_x.glsl", "iv_shapes.glsl"},
    {"hfellcyly", "hfEllCylY", k_group, k_center_rr, eval_ell_cyl_y, "hf_ellcyly", "ell_cyl_y.glsl",
     k_axis, iv_ell_cyl_y, "iv_ell_cyl_y.glsl", "iv_shapes.glsl"},
    {"hfellcylz", "hfEllCylZ", k_group, k_center_rr, eval_ell_cyl_z, "hf_ellcylz", "ell_cyl_z.glsl",
     k_axis, iv_ell_cyl_z, "iv_ell_cyl_z.glsl", "iv_shapes.glsl"},
    {"hfconex", "hfConeX", k_group, k_center_r, eval_cone_x, "hf_conex", "cone_x.glsl", k_axis,
     iv_cone_x, "iv_cone_x.glsl", "iv_shapes.glsl"},
    {"hfconey", "hfConeY", k_group, k_center_r, eval_cone_y, "hf_coney", "cone_y.glsl", k_axis,
     iv_cone_y, "iv_cone_y.glsl", "iv_shapes.glsl"},
    {"hfconez", "hfConeZ", k_group, k_center_r, eval_cone_z, "hf_conez", "cone_z.glsl", k_axis,
     iv_cone_z, "iv_cone_z.glsl", "iv_shapes.glsl"},
    {"hfellconex", "hfEllConeX", k_group, k_center_rr, eval_ell_cone_x, "hf_ellconex",
     "ell_cone_x.glsl", k_axis, iv_ell_cone_x, "iv_ell_cone_x.glsl", "iv_shapes.glsl"},
    {"hfellconey", "hfEllConeY", k_group, k_center_rr, eval_ell_cone_y, "hf_ellconey",
     "ell_cone_y.glsl", k_axis, iv_ell_cone_y, "iv_ell_cone_y.glsl", "iv_shapes.glsl"},
    {"hfellconez", "hfEllConeZ", k_group, k_center_rr, eval_ell_cone_z, "hf_ellconez",
     "ell_cone_z.glsl", k_axis, iv_ell_cone_z, "iv_ell_cone_z.glsl", "iv_shapes.glsl"},
    {"hftorusx", "hfTorusX", k_group, k_center_rr, eval_torus_x, "hf_torusx", "torus_x.glsl",
     k_axis, iv_torus_x, "iv_torus_x.glsl", "iv_shapes.glsl"},
    {"hftorusy", "hfTorusY", k_group, k_center_rr, eval_torus_y, "hf_torusy", "torus_y.glsl",
     k_axis, iv_torus_y, "iv_torus_y.glsl", "iv_shapes.glsl"},
    {"hftorusz", "hfTorusZ", k_group, k_center_rr, eval_torus_z, "hf_torusz", "torus_z.glsl",
     k_axis, iv_torus_z, "iv_torus_z.glsl", "iv_shapes.glsl"},
    {"hfblock", "hfBlock", k_group, k_center_rrr, eval_block, "hf_block", "block.glsl",
     "point.glsl", iv_block, "iv_block.glsl", "iv_shapes.glsl"},
    {"hfsuperell", "hfSuperell", k_group, k_center_5r, eval_superell, "hf_superell",
     "superell.glsl", "point.glsl,superell_value.glsl", iv_superell, "iv_superell.glsl",
     "iv_shapes.glsl,superell_value.glsl"},
    {"hfblobby", "hfBlobby", k_group, k_elements_5, eval_blobby, "hf_blobby", "blobby.glsl",
     "point.glsl", iv_blobby, "iv_blobby.glsl", "iv_shapes.glsl"},
    {"hfmetaball", "hfMetaball", k_group, k_elements_5, eval_metaball, "hf_metaball",
     "metaball.glsl", "point.glsl", iv_metaball, "iv_metaball.glsl", "iv_shapes.glsl"},
    {"hfsoft", "hfSoft", k_group, k_elements_4, eval_soft, "hf_soft", "soft.glsl", "point.glsl",
     iv_soft, "iv_soft.glsl", "iv_shapes.glsl"},
    {"hfnoiseg", "hfNoiseG", k_group, k_noise, eval_noise_g, "hf_noiseg", "noise_g.glsl",
     "point.glsl", iv_noise_g, "iv_noise_g.glsl", "iv_shapes.glsl"},
    {"hfbeziervolume", "hfBezierVolume", k_group, k_bezier, eval_bezier_volume, "hf_beziervolume",
     "bezier_volume.glsl", "point.glsl,bernstein.glsl", iv_bezier_volume, "iv_bezier_volume.glsl",
     "iv_shapes.glsl"},
};

} // namespace

std::span<const Builtin> primitive_builtins() { return k_rows; }

} // namespace hf
