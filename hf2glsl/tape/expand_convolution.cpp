// Tape forms of LIBRARY.md section 3 (hf2glsl/library/convolution.cpp, line for line) and of
// hfSawtooth (hf2glsl/library/distance.cpp). Their segments, S and R are constants in every
// model: the lowering needs them constant where the CPU code divides by them with a plain C
// division (the tape's division has the EPS rule) or fails on them.

#include <cmath>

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
    {"hfsawtooth", sawtooth},
};

} // namespace

std::span<const ExpansionRow> convolution_expansions() { return k_rows; }

} // namespace hf::tape
