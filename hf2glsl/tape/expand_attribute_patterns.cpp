// Tape forms of the rest of LIBRARY.md section 7 (hf2glsl/library/attributes.cpp, line for
// line): the toolbox, the tables, hfA_Union, hfA_Spline, hfA_CheckerBoard, hfA_RGBToHSV,
// hfA_RGBToHSV, hfA_HSVToRGB, hfA_NoiseG and the patterns. hfA_NoiseP and hfA_Turbulence
// (look-ups in the Perlin tables at point-dependent indices) have none.

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "hf2glsl/tape/expand.hpp"

namespace hf::tape {

namespace {

// The reference's `(int)v` (attributes.cpp's reference_int): truncation, INT_MIN outside int.
V reference_int(V v) {
    const V fits = logical_and(less(v.k(-2147483649.0), v), less(v, v.k(2147483648.0)));
    return select(fits, v.op(Op::Int), v.k(-2147483648.0));
}

// a == b in C (Equal has the EPS rule): false for NaN, as both comparisons are.
V exactly_equal(V a, V b) { return logical_and(less_equal(a, b), less_equal(b, a)); }

// Element `i` (possibly negative) of array argument `k`, 0 outside it.
V at_index(const Call& call, std::size_t k, long i) {
    return i < 0 ? V{&call.tape, call.tape.constant(0.0)}
                 : at(call, k, static_cast<std::size_t>(i));
}

// attributes.cpp's put: element `i` of array argument `k` becomes `value` where it exists.
void put(const Call& call, std::size_t k, std::size_t i, V value) {
    std::vector<Reg>& array = *call.args[k].array;
    if (i < array.size()) {
        array[i] = value.r;
    }
}

Reg floor_int(Call& call) { return reference_int(real(call, 0)).r; }

Reg smooth_step(Call& call) {
    const V f = real(call, 0);
    const V a = real(call, 1);
    const V b = real(call, 2);
    const V t = exact_divide(f - a, b - a);
    return select(less(b, f), f.k(1.0), select(less(f, a), f.k(0.0), t * t * (3.0 - 2.0 * t))).r;
}

Reg modulo(Call& call) {
    const V a = real(call, 0);
    const V b = real(call, 1);
    const V n = reference_int(exact_divide(a, b));
    const V rest = a - n * b;
    return select(less(rest, a.k(0.0)), rest + b, rest).r;
}

Reg wave(Call& call) {
    const V x = real(call, 0);
    const V c1 = real(call, 1);
    const V c2 = real(call, 2);
    const V c = plain_divide(1.0 + sin(real(call, 3) * x), 2.0);
    return select(less(c2, c1), c * (c1 - c2) + c2, c * (c2 - c1) + c1).r;
}

Reg attribute_union(Call& call) {
    const V f1 = real(call, 0);
    const V f2 = real(call, 1);
    const V result = f1 + f2 + sqrt_nonnegative(f1 * f1 + f2 * f2);
    const V writes = less(result.k(-k_eps), result);
    const V zero = f1.k(0.0);
    const V only_first = logical_and(less_equal(zero, f1), less(f2, zero));
    const V only_second = logical_and(less_equal(zero, f2), less(f1, zero));
    const V op =
        select(only_first, zero, select(only_second, f1.k(1.0), reference_int(real(call, 5))));
    std::vector<Reg>& out = *call.args[2].array;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const V c1 = at(call, 3, i);
        const V c2 = at(call, 4, i);
        const V old{&call.tape, out[i]};
        const V lower = select(less(c2, c1), c2, c1);
        const V higher = select(less(c2, c1), c1, c2);
        const auto is = [&](double k) { return exactly_equal(op, op.k(k)); };
        const V chosen = select(
            is(0), c1,
            select(is(1), c2,
                   select(is(2), c1 + c2, select(is(3), lower, select(is(4), higher, old)))));
        out[i] = select(writes, chosen, old).r;
    }
    return result.r;
}

// hfA_LookUpTable and hfA_SmoothLookUpTable: the entry of the first key interval that holds t,
// else the last entry. Each output element is a Select chain over the intervals, so an output
// array that is also the table or the keys (which the CPU code reads after its writes) has no
// tape form.
template <bool Smooth> Reg look_up(Call& call) {
    if (call.args[1].array == call.args[2].array || call.args[1].array == call.args[3].array) {
        call.reason = "with its output also an input has no tape form yet";
        return k_none;
    }
    const V t = real(call, 0);
    const std::vector<Reg>& keys = *call.args[3].array;
    std::vector<Reg>& out = *call.args[1].array;
    const long width = static_cast<long>(out.size());
    const long n = static_cast<long>(keys.size());
    const V searched = logical_not(less(t, at(call, 3, 0)));
    std::vector<V> holds;
    std::vector<V> mix;
    for (long i = 0; i + 1 < n; ++i) {
        const V lo = element(call, 3, static_cast<std::size_t>(i));
        const V hi = element(call, 3, static_cast<std::size_t>(i + 1));
        holds.push_back(logical_and(searched, logical_and(less_equal(lo, t), less(t, hi))));
        mix.push_back(exact_divide(t - lo, hi - lo));
    }
    for (long j = 0; j < width; ++j) {
        V value = at_index(call, 2, width * (n - 1) + j);
        for (long i = n - 2; i >= 0; --i) {
            const V entry = at_index(call, 2, width * i + j);
            const V l = mix[static_cast<std::size_t>(i)];
            const V v =
                Smooth ? (1.0 - l) * entry + l * at_index(call, 2, width * (i + 1) + j) : entry;
            value = select(holds[static_cast<std::size_t>(i)], v, value);
        }
        out[static_cast<std::size_t>(j)] = value.r;
    }
    return t.k(1.0).r;
}

// The Catmull-Rom segment at u of the knots from `span` on, element i of n.
V catmull_rom(const Call& call, long span, long n, long i, V u) {
    const V k0 = at_index(call, 1, (span + 0) * n + i);
    const V k1 = at_index(call, 1, (span + 1) * n + i);
    const V k2 = at_index(call, 1, (span + 2) * n + i);
    const V k3 = at_index(call, 1, (span + 3) * n + i);
    const V c3 = -0.5 * k0 + 1.5 * k1 + -1.5 * k2 + 0.5 * k3;
    const V c2 = 1.0 * k0 + -2.5 * k1 + 2.0 * k2 + -0.5 * k3;
    const V c1 = -0.5 * k0 + 0.0 * k1 + 0.5 * k2 + 0.0 * k3;
    const V c0 = 0.0 * k0 + 1.0 * k1 + 0.0 * k2 + 0.0 * k3;
    return ((c3 * u + c2) * u + c1) * u + c0;
}

// hfA_Spline: the span is a Select over the spans u can fall in (u in [0, 1] there; NaN u
// gives NaN on every span, and so the NaN default).
Reg spline(Call& call) {
    std::vector<Reg>& s = *call.args[0].array;
    const long n = static_cast<long>(s.size());
    const V one = real(call, 2).k(1.0);
    if (n == 0) {
        return one.r;
    }
    if (call.args[0].array == call.args[1].array) {
        call.reason = "with its output also its knots has no tape form yet";
        return k_none;
    }
    const long size = static_cast<long>(call.args[1].array->size()) / n;
    V u = exact_divide(real(call, 2) - real(call, 3), real(call, 4) - real(call, 3));
    const V zero = one.k(0.0);
    const long spans = size - 3;
    const V scaled = u * static_cast<double>(spans);
    V span = reference_int(scaled);
    span = select(less_equal(span.k(static_cast<double>(spans)), span),
                  span.k(static_cast<double>(spans - 3)), span);
    std::vector<long> candidates;
    for (long c = 0; c < spans; ++c) {
        candidates.push_back(c);
    }
    if (spans - 3 < 0 || spans - 3 >= spans) {
        candidates.push_back(spans - 3);
    }
    for (long i = 0; i < n; ++i) {
        V inner = one.k(std::numeric_limits<double>::quiet_NaN());
        for (auto it = candidates.rbegin(); it != candidates.rend(); ++it) {
            const V local = scaled - static_cast<double>(*it);
            inner = select(exactly_equal(span, span.k(static_cast<double>(*it))),
                           catmull_rom(call, *it, n, i, local), inner);
        }
        const V first = at_index(call, 1, i);
        const V last = at_index(call, 1, (size - 1) * n + i);
        s[static_cast<std::size_t>(i)] =
            select(less(u, zero), first, select(less(one, u), last, inner)).r;
    }
    return one.r;
}

Reg checker_board(Call& call) {
    V inside = real(call, 0).k(1.0);
    for (std::size_t i = 0; i < 3; ++i) {
        const V cell = at(call, 2, i) + at(call, 1, i);
        const V lmin = cell * exact_divide(at(call, 0, i), cell).op(Op::Floor);
        const V lmax = lmin + at(call, 1, i);
        inside = logical_and(inside,
                             logical_and(less(lmin, at(call, 0, i)), less(at(call, 0, i), lmax)));
    }
    const std::size_t count = call.args[4].array->size();
    if (count == call.args[5].array->size()) {
        for (std::size_t i = 0; i < count; ++i) {
            put(call, 3, i, select(inside, element(call, 4, i), element(call, 5, i)));
        }
    }
    return inside.k(1.0).r;
}

Reg rgb_to_hsv(Call& call) {
    const V r = at(call, 0, 0);
    const V g = at(call, 0, 1);
    const V b = at(call, 0, 2);
    const auto local_min = [](V x, V y) { return select(less(x, y), x, y); };
    const auto local_max = [](V x, V y) { return select(less(y, x), x, y); };
    const V lowest = local_min(r, local_min(g, b));
    const V highest = local_max(r, local_max(g, b));
    const V delta = highest - lowest;
    const V zero = r.k(0.0);
    const V s = select(less(zero, highest), exact_divide(delta, highest), zero);
    const auto only = [&](V c, V other) {
        return logical_and(exactly_equal(highest, c), logical_not(exactly_equal(highest, other)));
    };
    V h = zero;
    h = select(only(r, g), h + exact_divide(g - b, delta), h);
    h = select(only(g, b), h + (2.0 + exact_divide(b - r, delta)), h);
    h = select(only(b, r), h + (4.0 + exact_divide(r - g, delta)), h);
    h = select(less(zero, delta), h * 60.0, zero);
    put(call, 1, 0, h);
    put(call, 1, 1, s);
    put(call, 1, 2, highest);
    return r.k(1.0).r;
}

// fmod(h, 360) for |h| > 3.6e8: h - 360 trunc(h / 360), which is exact below 2^55 (360 q is a
// multiple of h's ulp), moved by 360 where the quotient's rounding was off by one.
V fmod_360(V h) {
    const V zero = h.k(0.0);
    const V r = h - 360.0 * plain_divide(h, 360.0).op(Op::Int);
    const V positive = less(zero, h);
    const V up = select(less(r, zero), r + 360.0, select(less_equal(h.k(360.0), r), r - 360.0, r));
    const V down =
        select(less(zero, r), r - 360.0, select(less_equal(r, h.k(-360.0)), r + 360.0, r));
    return select(positive, up, down);
}

// The CPU code's loops (h += 360 while h < 0; h -= 360 while h > 360): every step is exact
// (|h| <= 3.6e8: 360 is a multiple of h's ulp), so they end at the one value of h + 360 m in
// [0, 360) or (0, 360]; m from the quotient, which is off by at most one, then one step.
V wrap_360(V h) {
    const V zero = h.k(0.0);
    const V full = h.k(360.0);
    const V m_up = plain_divide(-h, 360.0).op(Op::Ceil);
    const V raised = h + 360.0 * m_up;
    const V from_below = select(less(raised, zero), raised + 360.0,
                                select(less_equal(full, raised), raised - 360.0, raised));
    const V m_down = plain_divide(h, 360.0).op(Op::Ceil) - 1.0;
    const V lowered = h - 360.0 * m_down;
    const V from_above = select(less(full, lowered), lowered - 360.0,
                                select(less_equal(lowered, zero), lowered + 360.0, lowered));
    return select(less(h, zero), from_below, select(less(full, h), from_above, h));
}

// hfA_HSVToRGB; its values differ from the CPU code's only for |h| >= 2^55 (fmod_360).
Reg hsv_to_rgb(Call& call) {
    V h = at(call, 0, 0);
    const V s = at(call, 0, 1);
    const V v = at(call, 0, 2);
    h = select(less(h.k(3.6e8), abs(h)), fmod_360(h), h);
    h = wrap_360(h);
    const V zero = h.k(0.0);
    const V one = h.k(1.0);
    const auto sixtieth = [](V x) { return plain_divide(x, 60.0); };
    const V first = less(h, h.k(120.0));
    const V second = less(h, h.k(240.0));
    V r = select(first, sixtieth(120.0 - h), select(second, zero, sixtieth(h - 240.0)));
    V g = select(first, sixtieth(h), select(second, sixtieth(240.0 - h), zero));
    V b = select(first, zero, select(second, sixtieth(h - 120.0), sixtieth(360.0 - h)));
    r = select(less(r, one), r, one);
    g = select(less(g, one), g, one);
    b = select(less(b, one), b, one);
    put(call, 1, 0, (1.0 - s + s * r) * v);
    put(call, 1, 1, (1.0 - s + s * g) * v);
    put(call, 1, 2, (1.0 - s + s * b) * v);
    return one.r;
}

// gardner_noise of attributes.cpp (a1 = 1).
V gardner_noise(V x, V y, V z, V freq, V phase) {
    const V a2x = freq * x;
    const V a2y = freq * y;
    const V a2z = freq * z;
    const V sx = sin(a2x);
    const V sy = sin(a2y);
    const V sz = sin(a2z);
    const double a1d = 1.0 / 1.17;
    const V sx2 = a1d * sin(plain_divide(a2x, 1.35) + phase * sz);
    const V sy2 = a1d * sin(plain_divide(a2y, 1.35) + phase * sx);
    const V sz2 = a1d * sin(plain_divide(a2z, 1.35) + phase * sy);
    const V product = (1.0 * sx + sx2) * (1.0 * sy + sy2) * (1.0 * sz + sz2);
    const double c = 2.17 / 1.17;
    const double c_min = std::pow(-1.0 * c, 3);
    const double c_max = -c_min;
    return plain_divide(product - c_min, c_max - c_min);
}

Reg noise_g(Call& call) {
    return gardner_noise(at(call, 0, 0), at(call, 0, 1), at(call, 0, 2), real(call, 1),
                         real(call, 2))
        .r;
}

V cycle(V value) {
    const V i = reference_int((value - value.op(Op::Floor)) * 1000.0);
    return plain_divide(1.0 + sin(plain_divide(i * 2.0 * std::numbers::pi, 1000.0)), 2.0);
}

// write_pattern_entry of attributes.cpp, step by step on the current registers (the keys and
// entries may be the output itself).
void write_pattern_entry(const Call& call, V noise, std::size_t out_k, std::size_t entries_k,
                         std::size_t keys_k, bool first_only) {
    const std::size_t width = call.args[out_k].array->size();
    const std::size_t n = call.args[keys_k].array->size();
    put(call, entries_k, n, noise.k(1.0 + 0.1));
    V done = noise.k(0.0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const V holds = logical_and(less_equal(element(call, keys_k, i), noise),
                                    less(noise, element(call, keys_k, i + 1)));
        const V writes = first_only ? logical_and(holds, logical_not(done)) : holds;
        for (std::size_t j = 0; j < width; ++j) {
            const V old = element(call, out_k, j);
            put(call, out_k, j, select(writes, at(call, entries_k, width * i + j), old));
        }
        done = first_only ? logical_or(done, holds) : done;
    }
}

Reg crackles(Call& call) {
    const V x = at(call, 0, 0);
    const V y = at(call, 0, 1);
    const V z = at(call, 0, 2);
    const V freq = real(call, 2);
    const V phase = plain_divide(
        sqrt_nonnegative(x * x) + sqrt_nonnegative(y * y) + sqrt_nonnegative(z * z), 3.0);
    const V noise_x = -1.0 + (gardner_noise(x, x, z, freq, phase) * 2.0);
    const V noise_y = -1.0 + (gardner_noise(y, y, x, freq, phase) * 2.0);
    const V noise_z = -1.0 + (gardner_noise(z, z, y, freq, phase) * 2.0);
    write_pattern_entry(call, cycle(noise_x + noise_y + noise_z), 1, 3, 4, false);
    return x.k(1.0).r;
}

// fmod(d, 1) of a d >= 0 is d - trunc(d) exactly (Frac).
Reg circles(Call& call) {
    const V x = at(call, 0, 0);
    const V y = at(call, 0, 1);
    const V z = at(call, 0, 2);
    const V noise = sqrt_nonnegative(x * x + y * y + z * z).op(Op::Frac);
    write_pattern_entry(call, noise, 1, 2, 3, true);
    return x.k(1.0).r;
}

constexpr ExpansionRow k_rows[] = {
    {"hfa_floor", floor_int},
    {"hfa_smoothstep", smooth_step},
    {"hfa_modulo", modulo},
    {"hfa_wave", wave},
    {"hfa_union", attribute_union},
    {"hfa_lookuptable", look_up<false>},
    {"hfa_smoothlookuptable", look_up<true>},
    {"hfa_spline", spline},
    {"hfa_checkerboard", checker_board},
    {"hfa_rgbtohsv", rgb_to_hsv},
    {"hfa_hsvtorgb", hsv_to_rgb},
    {"hfa_noiseg", noise_g},
    {"hfa_crackles", crackles},
    {"hfa_circles", circles},
};

} // namespace

std::span<const ExpansionRow> attribute_pattern_expansions() { return k_rows; }

} // namespace hf::tape
