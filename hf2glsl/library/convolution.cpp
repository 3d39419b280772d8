// LIBRARY.md section 3: convolution surfaces with the Cauchy kernel 1/(1 + S^2 r^2)^2
// (Yoshikawa 2000). Each returns the sum of its primitives' contributions minus the threshold;
// N is the length of the S array (of `end` for hfConvLineR). Twins: glsl/library/conv_*.glsl
// (file named in each row), shared kernels in conv_segment.glsl, conv_triangle_kernel.glsl and
// conv_arc_kernel.glsl.
//
// Run-time failures: the reference aborts on a zero-length segment. Where it would divide by
// zero instead (S = 0 for segments and triangles, R = 0 for hfConvLineR, a triangle without
// area) or read outside an array (hfConvMesh vertex indices), the evaluation fails too.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"

namespace hf {
namespace {

using glm::dvec3;
using library::Args;
using library::k_n_elements;
using library::k_point;
using library::k_real;
using library::point;

/// Degrees to radians with the reference's pi (hfConvArc.c: PI 3.141592).
constexpr double k_degree = 3.141592 / 180.0;

/// Triple k (elements 3k+1..3k+3) of an array.
dvec3 triple(const ArgValue& array, int k) {
    return {array.data[3 * k], array.data[3 * k + 1], array.data[3 * k + 2]};
}

// Shared kernels (twins: conv_segment.glsl, conv_triangle_kernel.glsl, conv_arc_kernel.glsl).

/// The kernel integrated along the segment b -> e (arc length), at point x. The segment must
/// have a non-zero length and s must not be 0. The reference's P^2 = 1 + S^2 (|d|^2 - t^2) and
/// Q^2 = 1 + S^2 (|d|^2 + l^2 - 2 l t) are computed from the distances to the line and to e,
/// which they equal, without the cancellation (it costs digits in float).
double segment_kernel(dvec3 x, dvec3 b, dvec3 e, double s) {
    const double l = glm::length(e - b);
    const dvec3 axis = (e - b) / l;
    const dvec3 d = x - b;
    const double t = glm::dot(d, axis);
    const dvec3 off_line = d - t * axis;
    const double s2 = s * s;
    const double p2 = 1.0 + s2 * glm::dot(off_line, off_line);
    const double p = std::sqrt(p2);
    const double q2 = 1.0 + s2 * glm::dot(x - e, x - e);
    return t / (2.0 * p2 * (p2 + s2 * t * t)) + (l - t) / (2.0 * p2 * q2) +
           (std::atan(s * t / p) + std::atan(s * (l - t) / p)) / (2.0 * s * p2 * p);
}

/// segment_kernel at squared distance r2 from the segment's line and position t along it
/// (the same closed form: |x - e|^2 = r2 + (l - t)^2). Adds the magnitudes of its terms to
/// `magnitude` (the scale of the point form's rounding).
double segment_kernel_rt(double r2, double t, double l, double s, double& magnitude) {
    const double s2 = s * s;
    const double p2 = 1.0 + s2 * r2;
    const double p = std::sqrt(p2);
    const double q2 = 1.0 + s2 * (r2 + (l - t) * (l - t));
    const double first = t / (2.0 * p2 * (p2 + s2 * t * t));
    const double second = (l - t) / (2.0 * p2 * q2);
    const double third = (std::abs(std::atan(s * t / p)) + std::abs(std::atan(s * (l - t) / p))) /
                         std::abs(2.0 * s * p2 * p);
    magnitude += std::abs(first) + std::abs(second) + third;
    return first + second +
           (std::atan(s * t / p) + std::atan(s * (l - t) / p)) / (2.0 * s * p2 * p);
}

/// s^3 times the kernel integrated over the triangle (a1, a2, a3) (area), at point x; s must not
/// be 0. (The reference's closed form carries the factor s^3; its segment and arc kernels do
/// not.) Sets `degenerate` and returns 0 when the triangle has no area: its longest edge has
/// length 0 or the height on that edge is at most EPS times its length (the reference divides by
/// zero). The reference's q = C^2 - v^2 with C^2 = 1/S^2 + |d|^2 - u^2, and C^2 - 2 v h + h^2,
/// are computed as 1/S^2 + w^2 and q + (v - h)^2, with w the distance from the triangle's plane,
/// which they equal (u, v, w are orthonormal coordinates), without the cancellation.
double triangle_kernel(dvec3 x, dvec3 a1, dvec3 a2, dvec3 a3, double s, bool& degenerate) {
    // Relabel the vertices so that a1-a2 is the longest edge, as the reference does.
    const double len0 = glm::length(a2 - a1);
    const double len1 = glm::length(a3 - a2);
    const double len2 = glm::length(a1 - a3);
    if (len1 >= len2 && len1 > len0) {
        const dvec3 first = a1;
        a1 = a2;
        a2 = a3;
        a3 = first;
    } else if (len2 >= len1 && len2 > len0) {
        const dvec3 first = a1;
        a1 = a3;
        a3 = a2;
        a2 = first;
    }
    const dvec3 a21 = a2 - a1;
    const double longest = glm::length(a21);
    if (longest == 0.0) {
        degenerate = true;
        return 0.0;
    }
    // The foot of the perpendicular from a3 on the line a1 a2.
    const dvec3 foot = a1 - glm::dot(a21, a1 - a3) / (longest * longest) * a21;
    const double h = glm::length(a3 - foot);
    if (h <= k_eps * longest) {
        degenerate = true;
        return 0.0;
    }
    degenerate = false;
    const dvec3 u_axis = glm::normalize(a2 - foot);
    const dvec3 v_axis = (a3 - foot) / h;
    const dvec3 d = x - foot;
    const double u = glm::dot(d, u_axis);
    const double v = glm::dot(d, v_axis);
    const double w = glm::dot(d, glm::cross(u_axis, v_axis));
    const double e1 = glm::length(a1 - foot);
    const double e2 = glm::length(a2 - foot);
    const double g = v - h;
    const double m = e2 * g + u * h;
    const double k = u * h - e1 * g;
    const double q = 1.0 / (s * s) + w * w;
    const double c2 = q + v * v;
    const double c = std::sqrt(c2);
    const double r2 = q + g * g;
    const double big_a = std::sqrt(e1 * e1 * r2 + h * h * (q + u * u) - 2.0 * e1 * h * u * g);
    const double big_b = std::sqrt(e2 * e2 * r2 + h * h * (q + u * u) + 2.0 * e2 * h * u * g);
    const double n1 = e1 + u;
    const double n2 = e2 - u;
    const double n3 = e1 * n1 + v * h;
    const double n4 = -e1 * u - g * h;
    const double n5 = -e2 * n2 - v * h;
    const double n6 = -e2 * u + g * h;
    const double arc1 = k * (std::atan(n3 / big_a) + std::atan(n4 / big_a)) / big_a;
    const double arc2 = m * (std::atan(n5 / big_b) + std::atan(n6 / big_b)) / big_b;
    const double arc3 = v * (std::atan(n1 / c) + std::atan(n2 / c)) / c;
    return (arc1 + arc2 + arc3) / (2.0 * q * s);
}

/// v rotated by the angle with cosine `cos_a` and sine `sin_a` about the unit axis k, as the
/// reference's Rodrigues matrix does.
dvec3 rotate_about(dvec3 k, double cos_a, double sin_a, dvec3 v) {
    const double t = 1.0 - cos_a;
    return {glm::dot(dvec3(cos_a + k.x * k.x * t, -k.z * sin_a + k.x * k.y * t,
                           k.y * sin_a + k.z * k.x * t),
                     v),
            glm::dot(dvec3(k.z * sin_a + k.x * k.y * t, cos_a + k.y * k.y * t,
                           -k.x * sin_a + k.y * k.z * t),
                     v),
            glm::dot(dvec3(-k.y * sin_a + k.z * k.x * t, k.x * sin_a + k.y * k.z * t,
                           cos_a + k.z * k.z * t),
                     v)};
}

/// The kernel integrated over the angle (radians, not arc length) along the arc of radius r in
/// the local plane z = 0 that starts on local +x and sweeps toward +y through `theta`, at the
/// local point q.
///
/// Rationale: the reference computes
/// P2 = -r^4 S^4 + 2 r^2 S^2 (S^2 (D - 2 z^2) - 1) - (1 + S^2 D)^2 and
/// f1 = b y/(x P2 (a x - b)) + (a rho^2 sin - b y)/(x P2 (a (x cos + y sin) - b)). Here P2 is
/// its factored form -(1 + S^2 ((r - rho)^2 + z^2)) (1 + S^2 ((r + rho)^2 + z^2)), without the
/// cancellation, and f1 is the same sum with the common factor x cancelled, so the reference's
/// 0/0 on the plane x = 0 is gone. P2 <= -1, so the reference's atanh branch (P2 >= 0) never
/// runs.
double arc_kernel(dvec3 q, double r, double s, double theta) {
    const double s2 = s * s;
    const double a = 2.0 * r * s2;
    const double rho2 = q.x * q.x + q.y * q.y;
    const double rho = std::sqrt(rho2);
    const double b = 1.0 + r * r * s2 + s2 * (rho2 + q.z * q.z);
    const double p2 = -(1.0 + s2 * ((r - rho) * (r - rho) + q.z * q.z)) *
                      (1.0 + s2 * ((r + rho) * (r + rho) + q.z * q.z));
    const double p1 = std::sqrt(-p2);
    const double p3 = p1 * p2;
    const double cos_t = std::cos(theta);
    const double sin_t = std::sin(theta);
    const double f1 = a * (b * q.y * (cos_t - 1.0) + a * rho2 * sin_t - b * q.x * sin_t) /
                      (p2 * (a * q.x - b) * (a * (q.x * cos_t + q.y * sin_t) - b));
    const double f2 = 2.0 * b *
                      (std::atan(-a * q.y / p1) +
                       std::atan((a * q.y - (a * q.x + b) * std::tan(theta / 2.0)) / p1)) /
                      p3;
    return f1 + f2;
}

// The functions, in LIBRARY.md order.

double eval_conv_point(Args args, EvalStatus&) {
    const dvec3 p = point(args[0]);
    const ArgValue& s = args[2];
    double f = 0.0;
    for (int n = 0; n < s.length; ++n) {
        const dvec3 d = triple(args[1], n) - p;
        const double k = 1.0 + s.data[n] * s.data[n] * glm::dot(d, d);
        f += 1.0 / (k * k);
    }
    return f - args[3].real;
}

double eval_conv_line(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const ArgValue& s = args[3];
    double f = 0.0;
    for (int n = 0; n < s.length; ++n) {
        const dvec3 b = triple(args[1], n);
        const dvec3 e = triple(args[2], n);
        if (glm::length(e - b) == 0.0) {
            status.fail("hfConvLine: segment of zero length");
            return 0.0;
        }
        if (s.data[n] == 0.0) {
            status.fail("hfConvLine: S is zero");
            return 0.0;
        }
        f += segment_kernel(p, b, e, s.data[n]);
    }
    return f - args[4].real;
}

double eval_conv_curve(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const ArgValue& s = args[2];
    double f = 0.0;
    for (int n = 0; n < s.length; ++n) {
        const dvec3 b = triple(args[1], n);
        const dvec3 e = triple(args[1], n + 1);
        if (glm::length(e - b) == 0.0) {
            status.fail("hfConvCurve: segment of zero length");
            return 0.0;
        }
        if (s.data[n] == 0.0) {
            status.fail("hfConvCurve: S is zero");
            return 0.0;
        }
        f += segment_kernel(p, b, e, s.data[n]);
    }
    return f - args[3].real;
}

/// S = 1/R for R < 1, else 1. The threshold is recomputed per segment (the last one counts) and
/// the sum is accumulated only while it is below 1, and clamped at 1.
double eval_conv_line_r(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const double r = args[3].real;
    if (r == 0.0) {
        status.fail("hfConvLineR: R is zero");
        return 0.0;
    }
    const double s = r < 1.0 ? 1.0 / r : 1.0;
    double f = 0.0;
    double threshold = 0.0;
    for (int n = 0; n < args[2].length / 3; ++n) {
        const dvec3 b = triple(args[1], n);
        const dvec3 e = triple(args[2], n);
        const double l = glm::length(e - b);
        if (l == 0.0) {
            status.fail("hfConvLineR: segment of zero length");
            return 0.0;
        }
        const double pt2 = 1.0 + s * s * r * r;
        const double pt = std::sqrt(pt2);
        const double qt2 = 1.0 + s * s * (r * r + l * l);
        threshold = l / (2.0 * pt2 * qt2) + std::atan(s * l / pt) / (2.0 * s * pt2 * pt);
        const double contribution = segment_kernel(p, b, e, s);
        if (f < 1.0) {
            f += contribution;
            if (f > 1.0) {
                f = 1.0;
            }
        }
    }
    return f - threshold;
}

double eval_conv_triangle(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const ArgValue& s = args[2];
    double f = 0.0;
    for (int n = 0; n < s.length; ++n) {
        if (s.data[n] == 0.0) {
            status.fail("hfConvTriangle: S is zero");
            return 0.0;
        }
        bool degenerate = false;
        f += triangle_kernel(p, triple(args[1], 3 * n), triple(args[1], 3 * n + 1),
                             triple(args[1], 3 * n + 2), s.data[n], degenerate);
        if (degenerate) {
            status.fail("hfConvTriangle: triangle without area");
            return 0.0;
        }
    }
    return f - args[3].real;
}

/// `tri` holds 1-based vertex numbers, truncated toward 0 as the reference's (int) cast does;
/// vertex k is triple k-1 of `vect`, so it must lie in 1..length(vect)/3.
double eval_conv_mesh(Args args, EvalStatus& status) {
    const dvec3 p = point(args[0]);
    const ArgValue& tri = args[2];
    const ArgValue& s = args[3];
    const int vertex_count = args[1].length / 3;
    double f = 0.0;
    for (int n = 0; n < s.length; ++n) {
        std::array<dvec3, 3> corner{};
        for (int j = 0; j < 3; ++j) {
            const double index = tri.data[3 * n + j];
            if (!(index >= 1.0 && index < vertex_count + 1.0)) {
                status.fail("hfConvMesh: vertex index out of range");
                return 0.0;
            }
            corner[j] = triple(args[1], static_cast<int>(index) - 1);
        }
        if (s.data[n] == 0.0) {
            status.fail("hfConvMesh: S is zero");
            return 0.0;
        }
        bool degenerate = false;
        f += triangle_kernel(p, corner[0], corner[1], corner[2], s.data[n], degenerate);
        if (degenerate) {
            status.fail("hfConvMesh: triangle without area");
            return 0.0;
        }
    }
    return f - args[4].real;
}

/// Angles in degrees. Side effects on the caller's arrays, as in the reference: angle[n] grows
/// by EPS on every call; theta[n] is clamped to 360 and, when above 180, set to 180 after its
/// excess has been handled as a second arc turned by a further -180 degrees.
double eval_conv_arc(Args args, EvalStatus&) {
    const ArgValue& radius = args[2];
    const ArgValue& theta = args[3];
    const ArgValue& angle = args[5];
    const ArgValue& s = args[6];
    double f = 0.0;
    // Each element is read when the reference reads it (hfConvArc.c), so that a call passing
    // one array as several arguments (theta and angle) sees the writes as the reference does.
    for (int n = 0; n < s.length; ++n) {
        const dvec3 center = triple(args[1], n);
        const double r = radius.data[n];
        angle.data[n] += k_eps;
        dvec3 k = triple(args[4], n) + dvec3(k_eps);
        double k_length = glm::length(k);
        if (k_length < k_eps) {
            k_length = k_eps;
        }
        k /= k_length;
        const double cos_a = std::cos(k_degree * -angle.data[n]);
        const double sin_a = std::sin(k_degree * -angle.data[n]);
        if (theta.data[n] > 360.0) {
            theta.data[n] = 360.0;
        }
        if (theta.data[n] > 180.0) {
            const double excess = (theta.data[n] - 180.0) * k_degree;
            theta.data[n] = 180.0;
            const dvec3 local = rotate_about(k, cos_a, sin_a, point(args[0]) - center);
            const dvec3 turned = rotate_about(dvec3(0.0, 0.0, 1.0), std::cos(k_degree * -180.0),
                                              std::sin(k_degree * -180.0), local);
            f += arc_kernel(turned, r, s.data[n], excess);
        }
        const double th = theta.data[n] * k_degree;
        const dvec3 local = rotate_about(k, cos_a, sin_a, point(args[0]) - center);
        f += arc_kernel(local, r, s.data[n], th);
    }
    return f - args[7].real;
}

// Interval forms (docs/interval.md). Each primitive's contribution is the Cauchy kernel
// k(r) = 1/(1 + S^2 r^2)^2, decreasing in the distance r, integrated over a point, segment,
// triangle or arc, so it is bounded by the kernel at bounds of the box's distance to the
// skeleton: from its centre's distance and the half-diagonal h (distance is 1-Lipschitz), and,
// for segments, from the box's intervals of the coordinates along and across the line. Twins:
// glsl/library/iv_conv_*.glsl, shared pieces in iv_conv.glsl.

using library::interval_point;
using library::IntervalArgs;
using library::IntervalVec3;

/// The box of an interval point: its centre and half-diagonal.
struct BoxExtent {
    dvec3 centre;
    double half_diagonal;
};

BoxExtent box_extent(const IntervalVec3& p) {
    const dvec3 lo(p.x.lo, p.y.lo, p.z.lo);
    const dvec3 hi(p.x.hi, p.y.hi, p.z.hi);
    return {0.5 * (lo + hi), 0.5 * glm::length(hi - lo)};
}

/// Triple k of an interval array as numbers; false when one is not a single number.
bool point_triple(const IntervalArg& array, int k, dvec3& out) {
    const Interval* v = array.data + 3 * k;
    if (!iv::is_point(v[0]) || !iv::is_point(v[1]) || !iv::is_point(v[2])) {
        return false;
    }
    out = {v[0].lo, v[1].lo, v[2].lo};
    return true;
}

/// Element n of an interval array as a number; false when it is not a single number.
bool point_element(const IntervalArg& array, int n, double& out) {
    out = array.data[n].lo;
    return iv::is_point(array.data[n]);
}

/// k(r) for r in [r_lo, r_hi] (r_lo >= 0): [k(r_hi), k(r_lo)].
Interval cauchy_kernel(double r_lo, double r_hi, double s) {
    auto k = [&](double r) {
        const double q = 1.0 + s * s * r * r;
        return 1.0 / (q * q);
    };
    return {k(r_hi), k(r_lo)};
}

/// The largest |k'(r)| = 4 S^2 r / (1 + S^2 r^2)^3 over [r_lo, r_hi] (its peak is at
/// r = 1 / (|S| sqrt 5)).
double kernel_slope(double r_lo, double r_hi, double s) {
    const double r = std::clamp(1.0 / (std::abs(s) * std::sqrt(5.0)), r_lo, r_hi);
    const double q = 1.0 + s * s * r * r;
    return 4.0 * s * s * r / (q * q * q);
}

/// The integral of k(|p - q|) over a whole plane at distance d >= 0 from p: an upper bound of
/// a triangle's kernel integral (of any size) in that plane, pi / (S^2 (1 + S^2 d^2)).
double plane_kernel_integral(double d, double s) {
    return std::numbers::pi / (s * s * (1.0 + s * s * d * d));
}

/// The integral of |k'(|p - q|)| over a whole plane at distance d >= 0 from p, which bounds the
/// gradient of a triangle's kernel integral in that plane: with b = |S| d,
/// 2 pi int_d^inf |k'(r)| r dr = (pi / |S|) (pi / 2 - atan b - b (b^2 - 1) / (1 + b^2)^2).
double plane_kernel_slope(double d, double s) {
    const double b = std::abs(s) * d;
    const double q = 1.0 + b * b;
    return std::numbers::pi / std::abs(s) *
           (0.5 * std::numbers::pi - std::atan(b) - b * (b * b - 1.0) / (q * q));
}

/// The common part of `a` and the value at the box's centre plus or minus slope times the
/// half-diagonal (a Lipschitz bound, tight for small boxes).
Interval with_slope(Interval a, double centre_value, double slope, double half_diagonal) {
    const double reach = slope * half_diagonal;
    const Interval lipschitz{centre_value - reach, centre_value + reach};
    const Interval common{std::max(a.lo, lipschitz.lo), std::min(a.hi, lipschitz.hi)};
    // Rounding of the closed form can put the centre's value just outside `a`.
    return common.lo <= common.hi ? common : lipschitz;
}

/// One segment's kernel over the box `p`: decreasing in the distance r to the line and, along
/// the line, largest at t = l/2 and decreasing away from it (its t-derivative is
/// k(t) - k(t - l)).
Interval iv_segment_kernel(const IntervalVec3& p, dvec3 b, dvec3 e, double s) {
    const double l = glm::length(e - b);
    const dvec3 axis = (e - b) / l;
    const IntervalVec3 d = library::sub(p, {iv::point(b.x), iv::point(b.y), iv::point(b.z)});
    auto along = [&](const dvec3& w) {
        return iv::add(iv::add(iv::mul(d.x, iv::point(w.x)), iv::mul(d.y, iv::point(w.y))),
                       iv::mul(d.z, iv::point(w.z)));
    };
    const Interval t = along(axis);
    // d - t axis = (I - axis axis^T) d, one linear form per component.
    const IntervalVec3 off{along(dvec3(1.0, 0.0, 0.0) - axis.x * axis),
                           along(dvec3(0.0, 1.0, 0.0) - axis.y * axis),
                           along(dvec3(0.0, 0.0, 1.0) - axis.z * axis)};
    Interval r2 = library::sum_of_squares(off);
    const BoxExtent box = box_extent(p);
    const dvec3 dc = box.centre - b;
    const double rc = glm::length(dc - glm::dot(dc, axis) * axis);
    const double r_lo = std::max(0.0, rc - box.half_diagonal);
    const double r_hi = rc + box.half_diagonal;
    r2 = {std::max({r2.lo, r_lo * r_lo, 0.0}), std::min(r2.hi, r_hi * r_hi)};
    const double top = std::clamp(0.5 * l, t.lo, t.hi);
    double magnitude = 0.0;
    const double upper = segment_kernel_rt(r2.lo, top, l, s, magnitude);
    const double lower = std::min(segment_kernel_rt(r2.hi, t.lo, l, s, magnitude),
                                  segment_kernel_rt(r2.hi, t.hi, l, s, magnitude));
    return iv::widen({lower, upper}, 64.0 * magnitude);
}

Interval iv_conv_point(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const IntervalArg& s = args[2];
    Interval f = iv::point(0.0);
    for (int n = 0; n < s.length; ++n) {
        const IntervalVec3 c{args[1].data[3 * n], args[1].data[3 * n + 1], args[1].data[3 * n + 2]};
        const Interval r2 = library::sum_of_squares(library::sub(c, p));
        const Interval k = iv::add(iv::point(1.0), iv::mul(iv::square(s.data[n]), r2));
        f = iv::add(f, iv::divide(iv::point(1.0), iv::square(k), status));
    }
    return iv::sub(f, args[3].real);
}

/// The sum of the segment kernels of consecutive segments `ends(n)` (hfConvLine, hfConvCurve).
template <class Ends>
Interval iv_segments(IntervalArgs args, const IntervalArg& s, Ends ends, const char* zero_length,
                     const char* zero_s, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    Interval f = iv::point(0.0);
    for (int n = 0; n < s.length; ++n) {
        dvec3 b;
        dvec3 e;
        double sn = 0.0;
        if (!ends(n, b, e) || !point_element(s, n, sn)) {
            status.give_up();
            return k_unknown_interval;
        }
        if (glm::length(e - b) == 0.0) {
            status.fail(zero_length);
            return iv::point(0.0);
        }
        if (sn == 0.0) {
            status.fail(zero_s);
            return iv::point(0.0);
        }
        f = iv::add(f, iv_segment_kernel(p, b, e, sn));
    }
    return f;
}

Interval iv_conv_line(IntervalArgs args, IntervalStatus& status) {
    const Interval f = iv_segments(
        args, args[3],
        [&](int n, dvec3& b, dvec3& e) {
            return point_triple(args[1], n, b) && point_triple(args[2], n, e);
        },
        "hfConvLine: segment of zero length", "hfConvLine: S is zero", status);
    return iv::sub(f, args[4].real);
}

Interval iv_conv_curve(IntervalArgs args, IntervalStatus& status) {
    const Interval f = iv_segments(
        args, args[2],
        [&](int n, dvec3& b, dvec3& e) {
            return point_triple(args[1], n, b) && point_triple(args[1], n + 1, e);
        },
        "hfConvCurve: segment of zero length", "hfConvCurve: S is zero", status);
    return iv::sub(f, args[3].real);
}

/// The accumulation of eval_conv_line_r (add while below 1, clamp at 1) is increasing in each
/// contribution, so it runs on the lower and the upper bounds alike.
Interval iv_conv_line_r(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    if (!iv::is_point(args[3].real)) {
        status.give_up();
        return k_unknown_interval;
    }
    const double r = args[3].real.lo;
    if (r == 0.0) {
        status.fail("hfConvLineR: R is zero");
        return iv::point(0.0);
    }
    const double s = r < 1.0 ? 1.0 / r : 1.0;
    Interval f = iv::point(0.0);
    double threshold = 0.0;
    for (int n = 0; n < args[2].length / 3; ++n) {
        dvec3 b;
        dvec3 e;
        if (!point_triple(args[1], n, b) || !point_triple(args[2], n, e)) {
            status.give_up();
            return k_unknown_interval;
        }
        const double l = glm::length(e - b);
        if (l == 0.0) {
            status.fail("hfConvLineR: segment of zero length");
            return iv::point(0.0);
        }
        const double pt2 = 1.0 + s * s * r * r;
        const double pt = std::sqrt(pt2);
        const double qt2 = 1.0 + s * s * (r * r + l * l);
        threshold = l / (2.0 * pt2 * qt2) + std::atan(s * l / pt) / (2.0 * s * pt2 * pt);
        const Interval contribution = iv_segment_kernel(p, b, e, s);
        auto accumulate = [](double sum, double c) {
            if (sum < 1.0) {
                sum += c;
                if (sum > 1.0) {
                    sum = 1.0;
                }
            }
            return sum;
        };
        f = iv::widen({accumulate(f.lo, contribution.lo), accumulate(f.hi, contribution.hi)});
    }
    return iv::sub(f, iv::point(threshold));
}

/// One triangle's s^3-scaled kernel over the box `p`: s^3 area [k(r_max), k(r_min)], with r_min
/// below the distance of every box point to the triangle (through its plane and its bounding
/// sphere about the centroid) and r_max above the largest distance to a vertex.
Interval iv_triangle_kernel(const IntervalVec3& p, dvec3 a1, dvec3 a2, dvec3 a3, double s,
                            IntervalStatus& status, const char* degenerate_message) {
    bool degenerate = false;
    triangle_kernel(a1, a1, a2, a3, s, degenerate);
    if (degenerate) {
        status.fail(degenerate_message);
        return iv::point(0.0);
    }
    const BoxExtent box = box_extent(p);
    const dvec3 normal = glm::cross(a2 - a1, a3 - a1);
    const double area = 0.5 * glm::length(normal);
    const double plane = std::abs(glm::dot(box.centre - a1, normal / (2.0 * area)));
    const dvec3 centroid = (a1 + a2 + a3) / 3.0;
    const double radius = std::max(
        {glm::length(a1 - centroid), glm::length(a2 - centroid), glm::length(a3 - centroid)});
    const double r_min =
        std::max({0.0, plane - box.half_diagonal,
                  glm::length(box.centre - centroid) - radius - box.half_diagonal});
    const double r_max = std::max({glm::length(box.centre - a1), glm::length(box.centre - a2),
                                   glm::length(box.centre - a3)}) +
                         box.half_diagonal;
    const double scale = s * s * s * area;
    // The kernel's integral over the triangle: between area k(r_max) and area k(r_min), and at
    // most its integral over the whole plane at the box's least distance to the plane; its
    // slope at most area max |k'| and the plane's integral of |k'| (the plane's bounds do not
    // grow with the triangle: several times tighter for a large one near the box).
    const double plane_min = std::max(0.0, plane - box.half_diagonal);
    const Interval kernel = cauchy_kernel(r_min, r_max, s);
    const Interval integral{area * kernel.lo,
                            std::min(area * kernel.hi, plane_kernel_integral(plane_min, s))};
    const double slope =
        std::min(area * kernel_slope(r_min, r_max, s), plane_kernel_slope(plane_min, s));
    const double cube = s * s * s;
    bool unused = false;
    const Interval r = with_slope(iv::mul(iv::point(cube), integral),
                                  triangle_kernel(box.centre, a1, a2, a3, s, unused),
                                  std::abs(cube) * slope, box.half_diagonal);
    // The point form's rounding at other points than the centre (none for a point box).
    return box.half_diagonal > 0.0 ? iv::widen(r, 1024.0 * std::abs(scale)) : r;
}

Interval iv_conv_triangle(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const IntervalArg& s = args[2];
    Interval f = iv::point(0.0);
    for (int n = 0; n < s.length; ++n) {
        dvec3 a1;
        dvec3 a2;
        dvec3 a3;
        double sn = 0.0;
        if (!point_triple(args[1], 3 * n, a1) || !point_triple(args[1], 3 * n + 1, a2) ||
            !point_triple(args[1], 3 * n + 2, a3) || !point_element(s, n, sn)) {
            status.give_up();
            return k_unknown_interval;
        }
        if (sn == 0.0) {
            status.fail("hfConvTriangle: S is zero");
            return iv::point(0.0);
        }
        f = iv::add(f, iv_triangle_kernel(p, a1, a2, a3, sn, status,
                                          "hfConvTriangle: triangle without area"));
    }
    return iv::sub(f, args[3].real);
}

Interval iv_conv_mesh(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const IntervalArg& tri = args[2];
    const IntervalArg& s = args[3];
    const int vertex_count = args[1].length / 3;
    Interval f = iv::point(0.0);
    for (int n = 0; n < s.length; ++n) {
        std::array<dvec3, 3> corner{};
        for (int j = 0; j < 3; ++j) {
            double index = 0.0;
            if (!point_element(tri, 3 * n + j, index)) {
                status.give_up();
                return k_unknown_interval;
            }
            if (!(index >= 1.0 && index < vertex_count + 1.0)) {
                status.fail("hfConvMesh: vertex index out of range");
                return iv::point(0.0);
            }
            if (!point_triple(args[1], static_cast<int>(index) - 1, corner[j])) {
                status.give_up();
                return k_unknown_interval;
            }
        }
        double sn = 0.0;
        if (!point_element(s, n, sn)) {
            status.give_up();
            return k_unknown_interval;
        }
        if (sn == 0.0) {
            status.fail("hfConvMesh: S is zero");
            return iv::point(0.0);
        }
        f = iv::add(f, iv_triangle_kernel(p, corner[0], corner[1], corner[2], sn, status,
                                          "hfConvMesh: triangle without area"));
    }
    return iv::sub(f, args[4].real);
}

/// As eval_conv_arc, with the same updates of `angle` and `theta` (single numbers). Each arc's
/// kernel integrated over its angle Theta lies in Theta [k(r_max), k(r_min)], with r_min below
/// the box's distance to the whole circle and r_max above its largest distance to a point of
/// the circle.
Interval iv_conv_arc(IntervalArgs args, IntervalStatus& status) {
    const IntervalVec3 p = interval_point(args[0]);
    const BoxExtent box = box_extent(p);
    const IntervalArg& radius = args[2];
    const IntervalArg& theta = args[3];
    const IntervalArg& angle = args[5];
    const IntervalArg& s = args[6];
    Interval f = iv::point(0.0);
    for (int n = 0; n < s.length; ++n) {
        dvec3 center;
        dvec3 k;
        double r = 0.0;
        double th = 0.0;
        double an = 0.0;
        double sn = 0.0;
        if (!point_triple(args[1], n, center) || !point_triple(args[4], n, k) ||
            !point_element(radius, n, r) || !point_element(angle, n, an) ||
            !point_element(s, n, sn)) {
            status.give_up();
            return k_unknown_interval;
        }
        an += k_eps;
        angle.data[n] = iv::point(an);
        // theta after the write to angle, as eval_conv_arc (they may be one array).
        if (!point_element(theta, n, th)) {
            status.give_up();
            return k_unknown_interval;
        }
        k += dvec3(k_eps);
        double k_length = glm::length(k);
        if (k_length < k_eps) {
            k_length = k_eps;
        }
        k /= k_length;
        const dvec3 local = rotate_about(k, std::cos(k_degree * -an), std::sin(k_degree * -an),
                                         box.centre - center);
        th = std::min(th, 360.0);
        // Above 180 degrees the arc is two arcs (the excess and 180) of the same circle.
        const double sweep = th * k_degree;
        double centre_value = 0.0;
        if (th > 180.0) {
            const dvec3 turned = rotate_about(dvec3(0.0, 0.0, 1.0), std::cos(k_degree * -180.0),
                                              std::sin(k_degree * -180.0), local);
            centre_value += arc_kernel(turned, r, sn, (th - 180.0) * k_degree);
            th = 180.0;
        }
        centre_value += arc_kernel(local, r, sn, th * k_degree);
        theta.data[n] = iv::point(th);
        const double rho = std::sqrt(local.x * local.x + local.y * local.y);
        const double ring = std::abs(r);
        const double near = std::sqrt((rho - ring) * (rho - ring) + local.z * local.z);
        const double far = std::sqrt((rho + ring) * (rho + ring) + local.z * local.z);
        const double r_min = std::max(0.0, near - box.half_diagonal);
        const double r_max = far + box.half_diagonal;
        const Interval bound =
            with_slope(iv::mul(iv::point(sweep), cauchy_kernel(r_min, r_max, sn)), centre_value,
                       std::abs(sweep) * kernel_slope(r_min, r_max, sn), box.half_diagonal);
        f = iv::add(f,
                    box.half_diagonal > 0.0 ? iv::widen(bound, 1024.0 * std::abs(sweep)) : bound);
    }
    return iv::sub(f, args[7].real);
}

/// A(3N): three elements per primitive.
constexpr ParamSpec k_triples{ArgKind::Array, {.per_n = 3}};
/// A(N): one element per primitive.
constexpr ParamSpec k_per_element{ArgKind::Array, {.per_n = 1}};
/// A(N) that hfConvArc writes into.
constexpr ParamSpec k_per_element_mutated{ArgKind::Array, {.per_n = 1}, true};

constexpr ParamSpec k_conv_point[] = {k_point, k_triples, k_n_elements, k_real};
constexpr ParamSpec k_conv_line[] = {k_point, k_triples, k_triples, k_n_elements, k_real};
constexpr ParamSpec k_conv_curve[] = {
    k_point, {ArgKind::Array, {.per_n = 3, .extra = 3}}, k_n_elements, k_real};
constexpr ParamSpec k_conv_line_r[] = {
    k_point, k_triples, {ArgKind::Array, {.per_n = 3, .defines_n = true}}, k_real};
constexpr ParamSpec k_conv_triangle[] = {
    k_point, {ArgKind::Array, {.per_n = 9}}, k_n_elements, k_real};
constexpr ParamSpec k_conv_mesh[] = {
    k_point, {ArgKind::Array, {.any = true}}, k_triples, k_n_elements, k_real};
constexpr ParamSpec k_conv_arc[] = {
    k_point,               // x
    k_triples,             // center
    k_per_element,         // radius
    k_per_element_mutated, // theta
    k_triples,             // axis
    k_per_element_mutated, // angle
    k_n_elements,          // S
    k_real,                // T
};

constexpr BuiltinGroup k_group = BuiltinGroup::Convolution;
constexpr std::string_view k_segment = "point.glsl,conv_segment.glsl";
constexpr std::string_view k_triangle = "point.glsl,conv_triangle_kernel.glsl";
constexpr std::string_view k_iv_triangle =
    "point.glsl,conv_triangle_kernel.glsl,iv_conv.glsl,iv_conv_triangle_bound.glsl";
constexpr std::string_view k_iv_arc = "point.glsl,conv_arc_kernel.glsl,iv_conv.glsl";

constexpr Builtin k_rows[] = {
    {"hfconvpoint", "hfConvPoint", k_group, k_conv_point, eval_conv_point, "hf_convpoint",
     "conv_point.glsl", "point.glsl", iv_conv_point, "iv_conv_point.glsl", ""},
    {"hfconvline", "hfConvLine", k_group, k_conv_line, eval_conv_line, "hf_convline",
     "conv_line.glsl", k_segment, iv_conv_line, "iv_conv_line.glsl", "iv_conv.glsl"},
    {"hfconvcurve", "hfConvCurve", k_group, k_conv_curve, eval_conv_curve, "hf_convcurve",
     "conv_curve.glsl", k_segment, iv_conv_curve, "iv_conv_curve.glsl", "iv_conv.glsl"},
    {"hfconvliner", "hfConvLineR", k_group, k_conv_line_r, eval_conv_line_r, "hf_convliner",
     "conv_line_r.glsl", k_segment, iv_conv_line_r, "iv_conv_line_r.glsl", "iv_conv.glsl"},
    {"hfconvtriangle", "hfConvTriangle", k_group, k_conv_triangle, eval_conv_triangle,
     "hf_convtriangle", "conv_triangle.glsl", k_triangle, iv_conv_triangle, "iv_conv_triangle.glsl",
     k_iv_triangle},
    {"hfconvmesh", "hfConvMesh", k_group, k_conv_mesh, eval_conv_mesh, "hf_convmesh",
     "conv_mesh.glsl", k_triangle, iv_conv_mesh, "iv_conv_mesh.glsl", k_iv_triangle},
    {"hfconvarc", "hfConvArc", k_group, k_conv_arc, eval_conv_arc, "hf_convarc", "conv_arc.glsl",
     "point.glsl,conv_arc_kernel.glsl", iv_conv_arc, "iv_conv_arc.glsl", k_iv_arc},
};

} // namespace

std::span<const Builtin> convolution_builtins() { return k_rows; }

} // namespace hf
