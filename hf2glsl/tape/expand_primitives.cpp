// Tape forms of LIBRARY.md section 2 (hf2glsl/library/primitives.cpp, line for line).

#include <algorithm>
#include <cmath>
#include <limits>

#include "hf2glsl/tape/expand.hpp"

namespace hf::tape {

namespace {

// point(args[0]) - point(args[1]).
V3 relative(const Call& call) { return point(call, 0) - point(call, 1); }

V cylinder_value(V u, V v, V r) { return square(r) - square(u) - square(v); }

V ell_cyl_value(V u, V v, V a, V b) {
    const V su = plain_divide(u, a);
    const V sv = plain_divide(v, b);
    return unless_degenerate(logical_or(tiny(a), tiny(b)), 1.0 - square(su) - square(sv));
}

V ell_cone_value(V axial, V u, V v, V a, V b) {
    const V su = divide(u, a);
    const V sv = divide(v, b);
    return square(axial) - square(su) - square(sv);
}

V torus_value(V axial, V u, V v, V ring, V tube) {
    return square(tube) - square(axial) - square(u) - square(v) - square(ring) +
           2.0 * ring * sqrt_nonnegative(square(u) + square(v));
}

Reg sphere(Call& call) {
    const V3 d = relative(call);
    const V r = real(call, 2);
    return (square(r) - dot3(d.x, d.y, d.z)).r;
}

Reg ellipsoid(Call& call) {
    const V a = real(call, 2);
    const V b = real(call, 3);
    const V c = real(call, 4);
    const V3 d = relative(call);
    const V3 s{plain_divide(d.x, a), plain_divide(d.y, b), plain_divide(d.z, c)};
    return unless_degenerate(logical_or(logical_or(tiny(a), tiny(b)), tiny(c)),
                             1.0 - dot3(s.x, s.y, s.z))
        .r;
}

template <int Axis> Reg cylinder(Call& call) {
    const V3 d = relative(call);
    const V r = real(call, 2);
    return (Axis == 0   ? cylinder_value(d.y, d.z, r)
            : Axis == 1 ? cylinder_value(d.x, d.z, r)
                        : cylinder_value(d.x, d.y, r))
        .r;
}

template <int Axis> Reg ell_cyl(Call& call) {
    const V3 d = relative(call);
    const V a = real(call, 2);
    const V b = real(call, 3);
    return (Axis == 0   ? ell_cyl_value(d.y, d.z, a, b)
            : Axis == 1 ? ell_cyl_value(d.x, d.z, a, b)
                        : ell_cyl_value(d.x, d.y, a, b))
        .r;
}

// The cones and elliptic cones.
template <int Axis> V axis_cone(const Call& call, V a, V b) {
    const AlongAxis d = along_axis<Axis>(relative(call));
    return ell_cone_value(d.axial, d.u, d.v, a, b);
}

template <int Axis> Reg cone(Call& call) {
    return axis_cone<Axis>(call, real(call, 2), real(call, 2)).r;
}

template <int Axis> Reg ell_cone(Call& call) {
    return axis_cone<Axis>(call, real(call, 2), real(call, 3)).r;
}

template <int Axis> Reg torus(Call& call) {
    const AlongAxis d = along_axis<Axis>(relative(call));
    return torus_value(d.axial, d.u, d.v, real(call, 2), real(call, 3)).r;
}

Reg block(Call& call) {
    const V3 e{real(call, 2), real(call, 3), real(call, 4)};
    const V zero = e.x.k(0.0);
    const V3 p = point(call, 0);
    const V3 vertex = point(call, 1);
    const V3 t{(p.x - vertex.x) * (vertex.x + e.x - p.x), (p.y - vertex.y) * (vertex.y + e.y - p.y),
               (p.z - vertex.z) * (vertex.z + e.z - p.z)};
    const V negative = logical_or(logical_or(less(e.x, zero), less(e.y, zero)), less(e.z, zero));
    return unless_degenerate(negative, set_intersection(set_intersection(t.x, t.y), t.z)).r;
}

// std::pow(x, y) for x >= 0 and a constant y, which the tape has no operation for: a whole
// y >= 1 by the power operation (by squaring, within rounding of pow), else exp(y log x) (within
// |y log x| units in the last place), and pow's value at x = 0. The power operation is 0 for
// x < EPS (ops::power's rule): there, up to y = 16, the power of x 2^60 times 2^(-60 y), which
// scales every product of the squaring exactly.
V pow_nonnegative(V x, double y) {
    TapeBuilder& tape = *x.t;
    if (y >= 1.0 && y == std::floor(y)) {
        const V power{&tape, tape.emit_unchecked(Op::Pow, x.r, tape.constant(y))};
        if (y > 16.0) {
            return power;
        }
        const V scaled{&tape, tape.emit_unchecked(Op::Pow, (x * 0x1p60).r, tape.constant(y))};
        return select(tiny(x), scaled * std::ldexp(1.0, static_cast<int>(-60.0 * y)), power);
    }
    const V at_zero = x.k(y > 0.0 ? 0.0 : y < 0.0 ? std::numeric_limits<double>::infinity() : 1.0);
    const V log_x{&tape, tape.emit_unchecked(Op::Log, x.r)};
    return select(less_equal(x, x.k(0.0)), at_zero, exp(x.k(y) * log_x));
}

// superell_value of primitives.cpp with constant s1, s2.
V superell_value(V3 s, double s1, double s2) {
    const V big = s.x.op(Op::Max, s.y);
    const V small = s.x.op(Op::Min, s.y);
    const V xy = select(
        less_equal(big, big.k(0.0)), big.k(0.0),
        pow_nonnegative(big, 2.0 / s1) *
            pow_nonnegative(1.0 + pow_nonnegative(plain_divide(small, big), 2.0 / s2), s2 / s1));
    const V w = pow_nonnegative(s.z, 2.0 / s1);
    return 1.0 - xy - w;
}

Reg superell(Call& call) {
    const V a = real(call, 2);
    const V b = real(call, 3);
    const V c = real(call, 4);
    const V s1 = real(call, 5);
    const V s2 = real(call, 6);
    if (!s1.constant() || !s2.constant()) {
        call.reason = "with s1 or s2 that depend on the point has no tape form yet";
        return k_none;
    }
    if (std::abs(s1.value()) < k_eps || std::abs(s2.value()) < k_eps) {
        return s1.k(k_sentinel).r;
    }
    const V3 d = relative(call);
    const V3 scaled{abs(plain_divide(d.x, a)), abs(plain_divide(d.y, b)),
                    abs(plain_divide(d.z, c))};
    return unless_degenerate(logical_or(logical_or(tiny(a), tiny(b)), tiny(c)),
                             superell_value(scaled, s1.value(), s2.value()))
        .r;
}

// Centre i of an N-element primitive: (x0[i], y0[i], z0[i]).
V3 element_center(const Call& call, std::size_t i) {
    return {element(call, 1, i), element(call, 2, i), element(call, 3, i)};
}

std::size_t element_count(const Call& call) { return call.args[1].array->size(); }

Reg blobby(Call& call) {
    const V3 p = point(call, 0);
    V sum = p.x.k(0.0);
    for (std::size_t i = 0; i < element_count(call); ++i) {
        const V3 d = p - element_center(call, i);
        sum = sum + element(call, 5, i) * exp(-element(call, 4, i) * dot3(d.x, d.y, d.z));
    }
    return (sum - real(call, 6)).r;
}

// An element radius of hfMetaball and hfSoft: it must be a constant (it decides whether the
// element counts), and what the kernel divides by (d, or d^2) at least EPS (a plain division).
enum class Radius { Skip, Counts, Unsupported };

Radius element_radius(Call& call, V d, bool squared) {
    if (!d.constant()) {
        call.reason = "with element radii that depend on the point has no tape form yet";
        return Radius::Unsupported;
    }
    if (!(d.value() > 0.0)) {
        return Radius::Skip;
    }
    if ((squared ? d.value() * d.value() : d.value()) < k_eps) {
        call.reason = "with an element radius it would divide by less than 1e-6 has no tape form "
                      "yet";
        return Radius::Unsupported;
    }
    return Radius::Counts;
}

Reg metaball(Call& call) {
    const V3 p = point(call, 0);
    V sum = p.x.k(0.0);
    for (std::size_t i = 0; i < element_count(call); ++i) {
        const V d = element(call, 5, i);
        const Radius radius = element_radius(call, d, false);
        if (radius != Radius::Counts) {
            if (radius == Radius::Unsupported) {
                return k_none;
            }
            continue;
        }
        const V3 delta = p - element_center(call, i);
        const V r = sqrt_nonnegative(dot3(delta.x, delta.y, delta.z));
        const V b = element(call, 4, i);
        const V rd = plain_divide(r, d);
        const V inner = b * (1.0 - 3.0 * rd * rd);
        const V outer = 1.5 * b * (1.0 - rd) * (1.0 - rd);
        const V term =
            select(less_equal(r, plain_divide(d, 3.0)), inner, select(less(r, d), outer, r.k(0.0)));
        sum = sum + term;
    }
    return (sum - real(call, 6)).r;
}

Reg soft(Call& call) {
    const V3 p = point(call, 0);
    V sum = p.x.k(0.0);
    for (std::size_t i = 0; i < element_count(call); ++i) {
        const V d = element(call, 4, i);
        const Radius radius = element_radius(call, d, true);
        if (radius != Radius::Counts) {
            if (radius == Radius::Unsupported) {
                return k_none;
            }
            continue;
        }
        const V d2 = d * d;
        const V3 delta = p - element_center(call, i);
        const V r2 = dot3(delta.x, delta.y, delta.z);
        const V q = plain_divide(r2, d2);
        const V value = 1.0 - plain_divide(22.0 * q, 9.0) + plain_divide(17.0 * q * q, 9.0) -
                        plain_divide(4.0 * q * q * q, 9.0);
        sum = sum + select(less_equal(sqrt_nonnegative(r2), d), value, r2.k(0.0));
    }
    return (sum - real(call, 5)).r;
}

Reg noise_g(Call& call) {
    const V3 p = point(call, 0);
    const V amp = real(call, 1);
    const V freq = real(call, 2);
    const V phase = real(call, 3);
    const V3 s{sin(freq * p.x), sin(freq * p.y), sin(freq * p.z)};
    const V amp2 = plain_divide(amp, 1.17);
    const V gx = amp * s.x + amp2 * sin(plain_divide(freq * p.x, 1.35) + phase * s.z);
    const V gy = amp * s.y + amp2 * sin(plain_divide(freq * p.y, 1.35) + phase * s.x);
    const V gz = amp * s.z + amp2 * sin(plain_divide(freq * p.z, 1.35) + phase * s.y);
    return (gx * gy * gz).r;
}

// C(deg, i) (1 - t)^(deg - i) t^i as primitives.cpp's bernstein, the factors in its order.
V bernstein(int i, int deg, V t) {
    V value = t.k(1.0);
    for (int q = 1; q <= i; ++q) {
        value = value * (t.k(static_cast<double>(deg - i + q) / q) * t);
    }
    for (int q = 0; q < deg - i; ++q) {
        value = value * (1.0 - t);
    }
    return value;
}

// The numbers of control values l, m, n decide the loops: they must be constants.
Reg bezier_volume(Call& call) {
    const V l = real(call, 1);
    const V m = real(call, 2);
    const V n = real(call, 3);
    if (!l.constant() || !m.constant() || !n.constant()) {
        call.reason = "with l, m or n that depend on the point has no tape form yet";
        return k_none;
    }
    const auto count = [](double c) { return c >= 1.0 ? std::trunc(c) : 0.0; };
    const double w_length = static_cast<double>(call.args[5].array->size());
    if (count(l.value()) * count(m.value()) * count(n.value()) > w_length) {
        call.tape.fail();
        return l.r;
    }
    const int size_l = static_cast<int>(std::min(count(l.value()), w_length));
    const int size_m = static_cast<int>(std::min(count(m.value()), w_length));
    const int size_n = static_cast<int>(std::min(count(n.value()), w_length));
    const V3 p = point(call, 0);
    const auto box = [&](std::size_t i) { return element(call, 4, i); };
    const V u = divide(p.x - box(0), box(3) - box(0));
    const V v = divide(p.y - box(1), box(4) - box(1));
    const V t = divide(p.z - box(2), box(5) - box(2));
    V value = p.x.k(0.0);
    for (int i = 0; i < size_l; ++i) {
        const V bu = bernstein(i, size_l - 1, u);
        for (int j = 0; j < size_m; ++j) {
            const V bt = bernstein(j, size_m - 1, t);
            const int row = (i * size_m + j) * size_n;
            for (int k = 0; k < size_n; ++k) {
                const V bv = bernstein(k, size_n - 1, v);
                value = value + bu * bt * bv * element(call, 5, static_cast<std::size_t>(row + k));
            }
        }
    }
    const V cx = (box(3) - p.x) * (p.x - box(0));
    const V cy = (box(4) - p.y) * (p.y - box(1));
    const V cz = (box(5) - p.z) * (p.z - box(2));
    const V cube = set_intersection(set_intersection(cx, cy), cz);
    return set_intersection(cube, value).r;
}

constexpr ExpansionRow k_rows[] = {
    {"hfsphere", sphere},         {"hfellipsoid", ellipsoid},
    {"hfcylinderx", cylinder<0>}, {"hfcylindery", cylinder<1>},
    {"hfcylinderz", cylinder<2>}, {"hfellcylx", ell_cyl<0>},
    {"hfellcyly", ell_cyl<1>},    {"hfellcylz", ell_cyl<2>},
    {"hfconex", cone<0>},         {"hfconey", cone<1>},
    {"hfconez", cone<2>},         {"hfellconex", ell_cone<0>},
    {"hfellconey", ell_cone<1>},  {"hfellconez", ell_cone<2>},
    {"hftorusx", torus<0>},       {"hftorusy", torus<1>},
    {"hftorusz", torus<2>},       {"hfblock", block},
    {"hfsuperell", superell},     {"hfblobby", blobby},
    {"hfmetaball", metaball},     {"hfsoft", soft},
    {"hfnoiseg", noise_g},        {"hfbeziervolume", bezier_volume},
};

} // namespace

std::span<const ExpansionRow> primitive_expansions() { return k_rows; }

} // namespace hf::tape
