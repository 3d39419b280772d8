// Tape forms of LIBRARY.md section 3 (hf2glsl/library/convolution.cpp, line for line) and of
// hfSawtooth (hf2glsl/library/distance.cpp). Their segments, S and R are constants in every
// model: the lowering needs them constant where the CPU code divides by them with a plain C
// division (the tape's division has the EPS rule) or fails on them.

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "hf2glsl/tape/expand.hpp"

namespace hf::tape {

namespace {

V dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V dot_self(V3 a) { return dot3(a.x, a.y, a.z); }

V3 triple(const Call& call, std::size_t k, std::size_t n) {
    return {element(call, k, 3 * n), element(call, k, 3 * n + 1), element(call, k, 3 * n + 2)};
}

bool constant(V3 v) { return v.x.constant() && v.y.constant() && v.z.constant(); }

// Whether the segment b -> e and its S can be lowered: constant, and the divisions of
// segment_kernel by its length and by 2 S at least EPS (a zero length or S fails the path).
bool lowerable_segment(Call& call, V3 b, V3 e, V s) {
    if (!constant(b) || !constant(e) || !s.constant()) {
        call.reason = "with segments or S that depend on the point has no tape form yet";
        return false;
    }
    const V l = sqrt_nonnegative(dot_self(e - b));
    if (l.value() == 0.0 || s.value() == 0.0) {
        call.tape.fail();
        return false;
    }
    if (!(l.value() >= k_eps) || !(std::abs(2.0 * s.value()) >= k_eps)) {
        call.reason = "with a segment or S below 1e-6 has no tape form yet";
        return false;
    }
    return true;
}

// segment_kernel of convolution.cpp.
V segment_kernel(V3 x, V3 b, V3 e, V s) {
    const V l = sqrt_nonnegative(dot_self(e - b));
    const V3 eb = e - b;
    const V3 axis{plain_divide(eb.x, l), plain_divide(eb.y, l), plain_divide(eb.z, l)};
    const V3 d = x - b;
    const V t = dot(d, axis);
    const V3 off_line{d.x - t * axis.x, d.y - t * axis.y, d.z - t * axis.z};
    const V s2 = square(s);
    const V p2 = 1.0 + s2 * dot_self(off_line);
    const V p = sqrt_nonnegative(p2);
    const V q2 = 1.0 + s2 * dot_self(x - e);
    return plain_divide(t, 2.0 * p2 * (p2 + s2 * t * t)) + plain_divide(l - t, 2.0 * p2 * q2) +
           plain_divide(atan(plain_divide(s * t, p)) + atan(plain_divide(s * (l - t), p)),
                        2.0 * s * p2 * p);
}

Reg conv_point(Call& call) {
    const V3 p = point(call, 0);
    V f = p.x.k(0.0);
    for (std::size_t n = 0; n < call.args[2].array->size(); ++n) {
        const V3 d = triple(call, 1, n) - p;
        const V s = element(call, 2, n);
        const V k = 1.0 + s * s * dot_self(d);
        f = f + plain_divide(1.0, square(k));
    }
    return (f - real(call, 3)).r;
}

// hfConvLine (`begin`, `end` arrays) and hfConvCurve (one polyline).
template <bool Curve> Reg conv_segments(Call& call) {
    const V3 p = point(call, 0);
    const std::size_t s_arg = Curve ? 2 : 3;
    V f = p.x.k(0.0);
    for (std::size_t n = 0; n < call.args[s_arg].array->size(); ++n) {
        const V3 b = triple(call, 1, n);
        const V3 e = Curve ? triple(call, 1, n + 1) : triple(call, 2, n);
        const V s = element(call, s_arg, n);
        if (!lowerable_segment(call, b, e, s)) {
            return p.x.k(0.0).r;
        }
        f = f + segment_kernel(p, b, e, s);
    }
    return (f - real(call, s_arg + 1)).r;
}

Reg conv_line_r(Call& call) {
    const V3 p = point(call, 0);
    const V r = real(call, 3);
    if (!r.constant()) {
        call.reason = "with an R that depends on the point has no tape form yet";
        return k_none;
    }
    if (r.value() == 0.0) {
        call.tape.fail();
        return r.r;
    }
    const V s = r.k(r.value() < 1.0 ? 1.0 / r.value() : 1.0);
    V f = p.x.k(0.0);
    V threshold = p.x.k(0.0);
    for (std::size_t n = 0; n < call.args[2].array->size() / 3; ++n) {
        const V3 b = triple(call, 1, n);
        const V3 e = triple(call, 2, n);
        if (!lowerable_segment(call, b, e, s)) {
            return r.r;
        }
        const V l = sqrt_nonnegative(dot_self(e - b));
        const V pt2 = 1.0 + s * s * r * r;
        const V pt = sqrt_nonnegative(pt2);
        const V qt2 = 1.0 + s * s * (r * r + l * l);
        threshold = plain_divide(l, 2.0 * pt2 * qt2) +
                    plain_divide(atan(plain_divide(s * l, pt)), 2.0 * s * pt2 * pt);
        const V contribution = segment_kernel(p, b, e, s);
        const V one = f.k(1.0);
        const V added = f + contribution;
        f = select(less(f, one), select(less(one, added), one, added), f);
    }
    return (f - threshold).r;
}

// A constant triple of array argument `k` as numbers.
glm::dvec3 numbers(V3 v) { return {v.x.value(), v.y.value(), v.z.value()}; }

V dot(V3 a, glm::dvec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// triangle_kernel of convolution.cpp for constant vertices and s (its C++ code computes the
// frame); false (and `degenerate`) for a triangle without area.
struct TriangleFrame {
    glm::dvec3 foot, u_axis, v_axis, normal;
    double h = 0.0, e1 = 0.0, e2 = 0.0;
};

bool triangle_frame(glm::dvec3 a1, glm::dvec3 a2, glm::dvec3 a3, TriangleFrame& frame) {
    const double len0 = glm::length(a2 - a1);
    const double len1 = glm::length(a3 - a2);
    const double len2 = glm::length(a1 - a3);
    if (len1 >= len2 && len1 > len0) {
        const glm::dvec3 first = a1;
        a1 = a2;
        a2 = a3;
        a3 = first;
    } else if (len2 >= len1 && len2 > len0) {
        const glm::dvec3 first = a1;
        a1 = a3;
        a3 = a2;
        a2 = first;
    }
    const glm::dvec3 a21 = a2 - a1;
    const double longest = glm::length(a21);
    if (longest == 0.0) {
        return false;
    }
    frame.foot = a1 - glm::dot(a21, a1 - a3) / (longest * longest) * a21;
    frame.h = glm::length(a3 - frame.foot);
    if (frame.h <= k_eps * longest) {
        return false;
    }
    frame.u_axis = glm::normalize(a2 - frame.foot);
    frame.v_axis = (a3 - frame.foot) / frame.h;
    frame.normal = glm::cross(frame.u_axis, frame.v_axis);
    frame.e1 = glm::length(a1 - frame.foot);
    frame.e2 = glm::length(a2 - frame.foot);
    return true;
}

V triangle_kernel(V3 x, const TriangleFrame& f, double s) {
    const V3 d{x.x - f.foot.x, x.y - f.foot.y, x.z - f.foot.z};
    const V u = dot(d, f.u_axis);
    const V v = dot(d, f.v_axis);
    const V w = dot(d, f.normal);
    const double h = f.h;
    const double e1 = f.e1;
    const double e2 = f.e2;
    const V g = v - h;
    const V m = e2 * g + u * h;
    const V k = u * h - e1 * g;
    const V q = 1.0 / (s * s) + w * w;
    const V c2 = q + v * v;
    const V c = sqrt_nonnegative(c2);
    const V r2 = q + g * g;
    const V big_a = sqrt_nonnegative(e1 * e1 * r2 + h * h * (q + u * u) - 2.0 * e1 * h * u * g);
    const V big_b = sqrt_nonnegative(e2 * e2 * r2 + h * h * (q + u * u) + 2.0 * e2 * h * u * g);
    const V n1 = e1 + u;
    const V n2 = e2 - u;
    const V n3 = e1 * n1 + v * h;
    const V n4 = -e1 * u - g * h;
    const V n5 = -e2 * n2 - v * h;
    const V n6 = -e2 * u + g * h;
    const V arc1 =
        exact_divide(k * (atan(exact_divide(n3, big_a)) + atan(exact_divide(n4, big_a))), big_a);
    const V arc2 =
        exact_divide(m * (atan(exact_divide(n5, big_b)) + atan(exact_divide(n6, big_b))), big_b);
    const V arc3 = exact_divide(v * (atan(exact_divide(n1, c)) + atan(exact_divide(n2, c))), c);
    return exact_divide(arc1 + arc2 + arc3, 2.0 * q * s);
}

// The sum of the triangles' kernels (corners[3 n .. 3 n + 2], s[n]) minus T; the path fails
// where the CPU code fails (S zero, a triangle without area: all constants here).
Reg triangles(Call& call, const std::vector<glm::dvec3>& corners, std::size_t s_arg,
              std::size_t t_arg) {
    const V3 p = point(call, 0);
    V f = p.x.k(0.0);
    for (std::size_t n = 0; n < call.args[s_arg].array->size(); ++n) {
        const V s = element(call, s_arg, n);
        if (!s.constant()) {
            call.reason = "with S that depends on the point has no tape form yet";
            return k_none;
        }
        TriangleFrame frame;
        if (s.value() == 0.0 ||
            !triangle_frame(corners[3 * n], corners[3 * n + 1], corners[3 * n + 2], frame)) {
            call.tape.fail();
            return f.r;
        }
        f = f + triangle_kernel(p, frame, s.value());
    }
    return (f - real(call, t_arg)).r;
}

constexpr const char* k_corners_reason =
    "with vertices that depend on the point has no tape form yet";

Reg conv_triangle(Call& call) {
    std::vector<glm::dvec3> corners;
    for (std::size_t n = 0; n < 3 * call.args[2].array->size(); ++n) {
        const V3 corner = triple(call, 1, n);
        if (!constant(corner)) {
            call.reason = k_corners_reason;
            return k_none;
        }
        corners.push_back(numbers(corner));
    }
    return triangles(call, corners, 2, 3);
}

Reg conv_mesh(Call& call) {
    const std::vector<Reg>& tri = *call.args[2].array;
    const double vertex_count = static_cast<double>(call.args[1].array->size() / 3);
    std::vector<glm::dvec3> corners;
    for (std::size_t n = 0; n < call.args[3].array->size(); ++n) {
        for (std::size_t j = 0; j < 3; ++j) {
            const V index{&call.tape, tri[3 * n + j]};
            if (!index.constant()) {
                call.reason = "with vertex indices that depend on the point has no tape form yet";
                return k_none;
            }
            if (!(index.value() >= 1.0 && index.value() < vertex_count + 1.0)) {
                call.tape.fail();
                return index.r;
            }
            const V3 corner = triple(call, 1, static_cast<std::size_t>(index.value()) - 1);
            if (!constant(corner)) {
                call.reason = k_corners_reason;
                return k_none;
            }
            corners.push_back(numbers(corner));
        }
        // The S check of this triangle comes after its indices in the CPU code: fail here.
        const V s = element(call, 3, n);
        if (s.constant() && s.value() == 0.0) {
            call.tape.fail();
            return s.r;
        }
    }
    return triangles(call, corners, 3, 4);
}

/// Degrees to radians with the reference's pi (convolution.cpp).
constexpr double k_degree = 3.141592 / 180.0;

// rotate_about of convolution.cpp: its matrix in numbers, times the vector.
V3 rotate_about(glm::dvec3 k, double cos_a, double sin_a, V3 v) {
    const double t = 1.0 - cos_a;
    return {dot(v, glm::dvec3(cos_a + k.x * k.x * t, -k.z * sin_a + k.x * k.y * t,
                              k.y * sin_a + k.z * k.x * t)),
            dot(v, glm::dvec3(k.z * sin_a + k.x * k.y * t, cos_a + k.y * k.y * t,
                              -k.x * sin_a + k.y * k.z * t)),
            dot(v, glm::dvec3(-k.y * sin_a + k.z * k.x * t, k.x * sin_a + k.y * k.z * t,
                              cos_a + k.z * k.z * t))};
}

// glm::dot(v, m) has the vector first; the products commute bit for bit.
V arc_kernel(V3 q, double r, double s, double theta) {
    const double s2 = s * s;
    const double a = 2.0 * r * s2;
    const V rho2 = q.x * q.x + q.y * q.y;
    const V rho = sqrt_nonnegative(rho2);
    const V b = 1.0 + r * r * s2 + s2 * (rho2 + q.z * q.z);
    const V r_minus = r - rho;
    const V r_plus = r + rho;
    const V p2 =
        -(1.0 + s2 * (r_minus * r_minus + q.z * q.z)) * (1.0 + s2 * (r_plus * r_plus + q.z * q.z));
    const V p1 = sqrt_nonnegative(-p2);
    const V p3 = p1 * p2;
    const double cos_t = std::cos(theta);
    const double sin_t = std::sin(theta);
    const V f1 = exact_divide(a * (b * q.y * (cos_t - 1.0) + a * rho2 * sin_t - b * q.x * sin_t),
                              p2 * (a * q.x - b) * (a * (q.x * cos_t + q.y * sin_t) - b));
    const V f2 =
        exact_divide(2.0 * b *
                         (atan(exact_divide(-a * q.y, p1)) +
                          atan(exact_divide(a * q.y - (a * q.x + b) * std::tan(theta / 2.0), p1))),
                     p3);
    return f1 + f2;
}

// eval_conv_arc: the arrays are read and written (angle grows by EPS, theta is clamped) in the
// CPU code's order, so that one array passed twice sees the same writes.
Reg conv_arc(Call& call) {
    std::vector<Reg>& theta = *call.args[3].array;
    std::vector<Reg>& angle = *call.args[5].array;
    const V3 x = point(call, 0);
    V f = x.x.k(0.0);
    for (std::size_t n = 0; n < call.args[6].array->size(); ++n) {
        const V3 center = triple(call, 1, n);
        const V r = element(call, 2, n);
        const V s = element(call, 6, n);
        const V3 axis = triple(call, 4, n);
        if (!constant(center) || !r.constant() || !s.constant() || !constant(axis) ||
            !call.tape.is_constant(angle[n]) || !call.tape.is_constant(theta[n])) {
            call.reason = "with arcs that depend on the point has no tape form yet";
            return k_none;
        }
        angle[n] = call.tape.constant(call.tape.value(angle[n]) + k_eps);
        glm::dvec3 k = numbers(axis) + glm::dvec3(k_eps);
        double k_length = glm::length(k);
        if (k_length < k_eps) {
            k_length = k_eps;
        }
        k /= k_length;
        const double cos_a = std::cos(k_degree * -call.tape.value(angle[n]));
        const double sin_a = std::sin(k_degree * -call.tape.value(angle[n]));
        if (call.tape.value(theta[n]) > 360.0) {
            theta[n] = call.tape.constant(360.0);
        }
        if (call.tape.value(theta[n]) > 180.0) {
            const double excess = (call.tape.value(theta[n]) - 180.0) * k_degree;
            theta[n] = call.tape.constant(180.0);
            const V3 local = rotate_about(k, cos_a, sin_a, point(call, 0) - center);
            const V3 turned = rotate_about(glm::dvec3(0.0, 0.0, 1.0), std::cos(k_degree * -180.0),
                                           std::sin(k_degree * -180.0), local);
            f = f + arc_kernel(turned, r.value(), s.value(), excess);
        }
        const double th = call.tape.value(theta[n]) * k_degree;
        const V3 local = rotate_about(k, cos_a, sin_a, point(call, 0) - center);
        f = f + arc_kernel(local, r.value(), s.value(), th);
    }
    return (f - real(call, 7)).r;
}

Reg sawtooth(Call& call) {
    const V t = real(call, 0);
    const V n_arg = real(call, 1);
    const V a = real(call, 2);
    const V f = real(call, 3);
    if (!n_arg.constant() || !a.constant()) {
        call.reason = "with n or a that depend on the point has no tape form yet";
        return k_none;
    }
    const double n = std::trunc(n_arg.value());
    if (n <= 1.0) {
        return t.k(0.0).r;
    }
    if (!(n <= k_loop_cap) || a.value() == 0.0) {
        call.tape.fail();
        return t.k(0.0).r;
    }
    constexpr double k_pi = 3.14159265358979323846;
    V sum = t.k(0.5);
    for (int i = 1; i < static_cast<int>(n); ++i) {
        sum = sum - plain_divide(sin(2.0 * k_pi * t.k(i) * f * t), static_cast<double>(i));
    }
    return (sum * t.k(2.0 / (a.value() * k_pi))).r;
}

constexpr ExpansionRow k_rows[] = {
    {"hfconvpoint", conv_point},
    {"hfconvline", conv_segments<false>},
    {"hfconvcurve", conv_segments<true>},
    {"hfconvliner", conv_line_r},
    {"hfconvtriangle", conv_triangle},
    {"hfconvmesh", conv_mesh},
    {"hfconvarc", conv_arc},
    {"hfsawtooth", sawtooth},
};

} // namespace

std::span<const ExpansionRow> convolution_expansions() { return k_rows; }

} // namespace hf::tape
