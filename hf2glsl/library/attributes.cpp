// LIBRARY.md section 7: the attribute functions of HyperFun 2 (the `s` array). They parse and
// type-check with the kinds of the reference's registration table (int_global.c). Each computes
// what the reference's src/hflibrary_lib/hfA_*.c computes (values and the arrays it writes), with
// the decisions of docs/semantics-attributes.md; its GLSL twin is glsl/library/a_*.glsl.

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <vector>

#include "hf2glsl/library/groups.hpp"
#include "hf2glsl/library/library_util.hpp"
#include "hf2glsl/library/perlin.hpp"

namespace hf {
namespace {

using library::Args;
using library::IntervalArgs;
using library::k_perlin_size;
using library::k_real;
using library::perlin_tables;

// The reference reads and writes its arrays without looking at their lengths. Here a read past
// an array's end (or before its start) gives 0 and a write there is dropped, so that a short
// array never reaches other storage; within the lengths the results are the reference's.

/// Element `i` of an array argument, 0 outside it.
double at(const ArgValue& array, long i) {
    return i >= 0 && i < array.length ? array.data[i] : 0.0;
}

/// Sets element `i` of an array argument when it exists.
void put(const ArgValue& array, long i, double v) {
    if (i >= 0 && i < array.length) {
        array.data[i] = v;
    }
}

/// The reference's `(int)v` as x86-64 computes it: truncation, and INT_MIN where the value does
/// not fit an int (NaN included), which C leaves undefined.
int reference_int(double v) {
    if (!(v > -2147483649.0 && v < 2147483648.0)) {
        return INT_MIN;
    }
    return static_cast<int>(v);
}

// ---- (a) colours -------------------------------------------------------------------------

/// hfA_SetColor(f, s, r, g, b): s[1..3] = r, g, b where f >= 0; 1.
double eval_set_color(Args args, EvalStatus&) {
    if (args[0].real >= 0.0) {
        put(args[1], 0, args[2].real);
        put(args[1], 1, args[3].real);
        put(args[1], 2, args[4].real);
    }
    return 1.0;
}

/// hfA_SetAttributes(f, s, s1): s = s1 over the shorter length where f >= 0; 1.
double eval_set_attributes(Args args, EvalStatus&) {
    if (args[0].real >= 0.0) {
        const int n = std::min(args[1].length, args[2].length);
        for (int i = 0; i < n; ++i) {
            args[1].data[i] = args[2].data[i];
        }
    }
    return 1.0;
}

/// The blend of hfA_Lerp and hfA_Cerp: s = s1 where t < 0, s2 where t > 1, else (1-t) s1 + t s2,
/// over s's length (as the reference).
void blend_attributes(Args args, double t) {
    const ArgValue& s = args[0];
    for (int i = 0; i < s.length; ++i) {
        const double v1 = at(args[1], i);
        const double v2 = at(args[2], i);
        s.data[i] = t < 0.0 ? v1 : (t > 1.0 ? v2 : (1.0 - t) * v1 + t * v2);
    }
}

/// (f - fmin) / (fmax - fmin) of hfA_Lerp and hfA_Cerp: a plain C division (no EPS check).
double lerp_parameter(Args args) {
    return (args[3].real - args[4].real) / (args[5].real - args[4].real);
}

/// hfA_Lerp(s, s1, s2, f, fmin, fmax): returns t = (f - fmin) / (fmax - fmin), not clamped.
double eval_lerp(Args args, EvalStatus&) {
    const double t = lerp_parameter(args);
    blend_attributes(args, t);
    return t;
}

/// hfA_Cerp: as hfA_Lerp with t replaced by t^2 (3 - 2t) before the tests (so t = -1 gives 5,
/// that is s2, as in the reference).
double eval_cerp(Args args, EvalStatus&) {
    double t = lerp_parameter(args);
    t = t * t * (3.0 - 2.0 * t);
    blend_attributes(args, t);
    return t;
}

/// hfA_HSVToRGB(input, output): input = (h in degrees, s, v); 1.
double eval_hsv_to_rgb(Args args, EvalStatus&) {
    double h = at(args[0], 0);
    const double s = at(args[0], 1);
    const double v = at(args[0], 2);
    // The reference adds or subtracts 360 until h is in [0, 360], which never ends for huge or
    // infinite h; far from the range fmod does it in one step (infinite h gives NaN).
    if (std::abs(h) > 3.6e8) {
        h = std::fmod(h, 360.0);
    }
    while (h < 0.0) {
        h += 360.0;
    }
    while (h > 360.0) {
        h -= 360.0;
    }
    double r;
    double g;
    double b;
    if (h < 120.0) {
        r = (120.0 - h) / 60.0;
        g = h / 60.0;
        b = 0.0;
    } else if (h < 240.0) {
        r = 0.0;
        g = (240.0 - h) / 60.0;
        b = (h - 120.0) / 60.0;
    } else {
        r = (h - 240.0) / 60.0;
        g = 0.0;
        b = (360.0 - h) / 60.0;
    }
    r = r < 1.0 ? r : 1.0;
    g = g < 1.0 ? g : 1.0;
    b = b < 1.0 ? b : 1.0;
    put(args[1], 0, (1.0 - s + s * r) * v);
    put(args[1], 1, (1.0 - s + s * g) * v);
    put(args[1], 2, (1.0 - s + s * b) * v);
    return 1.0;
}

/// hfA_RGBToHSV(input, output): output = (h in degrees, s, v); 1.
double eval_rgb_to_hsv(Args args, EvalStatus&) {
    const double r = at(args[0], 0);
    const double g = at(args[0], 1);
    const double b = at(args[0], 2);
    // The reference's LocalMIN and LocalMAX (a < b ? a : b), which std::min and std::max are not
    // for NaN.
    const auto local_min = [](double x, double y) { return x < y ? x : y; };
    const auto local_max = [](double x, double y) { return x > y ? x : y; };
    const double lowest = local_min(r, local_min(g, b));
    const double highest = local_max(r, local_max(g, b));
    const double delta = highest - lowest;
    const double s = highest > 0.0 ? delta / highest : 0.0;
    double h = 0.0;
    if (delta > 0.0) {
        if (highest == r && highest != g) {
            h += (g - b) / delta;
        }
        if (highest == g && highest != b) {
            h += 2.0 + (b - r) / delta;
        }
        if (highest == b && highest != r) {
            h += 4.0 + (r - g) / delta;
        }
        h *= 60.0;
    }
    put(args[1], 0, h);
    put(args[1], 1, s);
    put(args[1], 2, highest);
    return 1.0;
}

// ---- (b) toolbox ---------------------------------------------------------------------------

/// hfA_Clamp(f, a, b): a where f < a, else b where f > b, else f.
double eval_clamp(Args args, EvalStatus&) {
    const double f = args[0].real;
    const double a = args[1].real;
    const double b = args[2].real;
    return f < a ? a : (f > b ? b : f);
}

/// hfA_Floor(a): the reference's `(int)a`, which truncates towards 0 (-1.5 gives -1).
double eval_floor(Args args, EvalStatus&) { return reference_int(args[0].real); }

/// hfA_Pulse(f, a, b): 1 where a <= f <= b, else 0.
double eval_pulse(Args args, EvalStatus&) {
    const double f = args[0].real;
    return f < args[1].real || f > args[2].real ? 0.0 : 1.0;
}

/// hfA_Step(f, a): 0 where f < a, else 1.
double eval_step(Args args, EvalStatus&) { return args[0].real < args[1].real ? 0.0 : 1.0; }

/// hfA_SmoothStep(f, a, b): 1 where f > b, 0 where f < a, else t^2 (3 - 2t), t = (f-a)/(b-a).
double eval_smooth_step(Args args, EvalStatus&) {
    const double f = args[0].real;
    const double a = args[1].real;
    const double b = args[2].real;
    if (f > b) {
        return 1.0;
    }
    if (f < a) {
        return 0.0;
    }
    const double t = (f - a) / (b - a);
    return t * t * (3.0 - 2.0 * t);
}

/// hfA_Modulo(a, b): a - n b with n = (int)(a / b), plus b where that is negative.
double eval_modulo(Args args, EvalStatus&) {
    double a = args[0].real;
    const double b = args[1].real;
    const int n = reference_int(a / b);
    a -= n * b;
    if (a < 0.0) {
        a += b;
    }
    return a;
}

/// hfA_Wave(x, borne1, borne2, freq): c = (1 + sin(freq x)) / 2 mapped onto [min, max] of the
/// two bounds.
double eval_wave(Args args, EvalStatus&) {
    const double x = args[0].real;
    const double c1 = args[1].real;
    const double c2 = args[2].real;
    const double c = (1.0 + std::sin(args[3].real * x)) / 2.0;
    return c1 > c2 ? c * (c1 - c2) + c2 : c * (c2 - c1) + c1;
}

// ---- (c) tables, union, spline, checker board ------------------------------------------------

/// hfA_Union(f1, f2, output, input1, input2, operator): the R-union f1 + f2 + sqrt(f1^2 + f2^2),
/// returned; where it is > -EPS, output (over its length) = input1 where only f1 >= 0, input2
/// where only f2 >= 0, else by operator 0: input1, 1: input2, 2: their sum, 3: their minimum,
/// 4: their maximum (elementwise; other operators write nothing).
double eval_union(Args args, EvalStatus&) {
    const double f1 = args[0].real;
    const double f2 = args[1].real;
    const ArgValue& out = args[2];
    const double result = f1 + f2 + std::sqrt(f1 * f1 + f2 * f2);
    if (!(result > -k_eps)) {
        return result;
    }
    int op = reference_int(args[5].real);
    if (f1 >= 0.0 && f2 < 0.0) {
        op = 0;
    } else if (f2 >= 0.0 && f1 < 0.0) {
        op = 1;
    }
    for (int i = 0; i < out.length; ++i) {
        const double c1 = at(args[3], i);
        const double c2 = at(args[4], i);
        switch (op) {
        case 0:
            out.data[i] = c1;
            break;
        case 1:
            out.data[i] = c2;
            break;
        case 2:
            out.data[i] = c1 + c2;
            break;
        case 3:
            out.data[i] = c1 > c2 ? c2 : c1;
            break;
        case 4:
            out.data[i] = c1 > c2 ? c1 : c2;
            break;
        default:
            break;
        }
    }
    return result;
}

/// hfA_LookUpTable and hfA_SmoothLookUpTable(t, output, input_attr, input_map): input_map holds
/// n ascending keys, input_attr n entries of output's length. For key[i] <= t < key[i+1] the
/// output is entry i (smooth: entry i and i+1 mixed linearly); otherwise the last entry. As in
/// the reference, t < key[1] also ends with the last entry (it writes the first, then, having
/// found no interval, the last over it).
double look_up(Args args, bool smooth) {
    const double t = args[0].real;
    const ArgValue& out = args[1];
    const ArgValue& entries = args[2];
    const ArgValue& keys = args[3];
    const long width = out.length;
    const long n = keys.length;
    if (!(t < at(keys, 0))) {
        for (long i = 0; i + 1 < n; ++i) {
            if (t >= keys.data[i] && t < keys.data[i + 1]) {
                const double l = (t - keys.data[i]) / (keys.data[i + 1] - keys.data[i]);
                for (long j = 0; j < width; ++j) {
                    out.data[j] = smooth ? (1.0 - l) * at(entries, width * i + j) +
                                               l * at(entries, width * (i + 1) + j)
                                         : at(entries, width * i + j);
                }
                return 1.0;
            }
        }
    }
    for (long j = 0; j < width; ++j) {
        out.data[j] = at(entries, width * (n - 1) + j);
    }
    return 1.0;
}

double eval_look_up_table(Args args, EvalStatus&) { return look_up(args, false); }

double eval_smooth_look_up_table(Args args, EvalStatus&) { return look_up(args, true); }

/// hfA_Spline(s, knots, x, xmin, xmax): a Catmull-Rom spline through knots (N = s's length values
/// each) at u = (x - xmin) / (xmax - xmin): the first knot for u < 0, the last for u > 1.
double eval_spline(Args args, EvalStatus&) {
    const ArgValue& s = args[0];
    const ArgValue& knot = args[1];
    const long n = s.length;
    if (n == 0) {
        return 1.0;
    }
    const long size = knot.length / n;
    double u = (args[2].real - args[3].real) / (args[4].real - args[3].real);
    if (u < 0.0) {
        for (long i = 0; i < n; ++i) {
            s.data[i] = at(knot, i);
        }
    } else if (u > 1.0) {
        for (long i = 0; i < n; ++i) {
            s.data[i] = at(knot, (size - 1) * n + i);
        }
    } else {
        const long spans = size - 3;
        u *= static_cast<double>(spans);
        long span = reference_int(u);
        // The reference's choice for u = 1 (span == spans): three spans back.
        if (span >= spans) {
            span = spans - 3;
        }
        u -= static_cast<double>(span);
        for (long i = 0; i < n; ++i) {
            const double k0 = at(knot, (span + 0) * n + i);
            const double k1 = at(knot, (span + 1) * n + i);
            const double k2 = at(knot, (span + 2) * n + i);
            const double k3 = at(knot, (span + 3) * n + i);
            const double c3 = -0.5 * k0 + 1.5 * k1 + -1.5 * k2 + 0.5 * k3;
            const double c2 = 1.0 * k0 + -2.5 * k1 + 2.0 * k2 + -0.5 * k3;
            const double c1 = -0.5 * k0 + 0.0 * k1 + 0.5 * k2 + 0.0 * k3;
            const double c0 = 0.0 * k0 + 1.0 * k1 + 0.0 * k2 + 0.0 * k3;
            s.data[i] = ((c3 * u + c2) * u + c1) * u + c0;
        }
    }
    return 1.0;
}

/// hfA_CheckerBoard(x, block_size, gap_size, output, input_block, input_gap): cells of size
/// block + gap per axis; strictly inside a cell's block part output = input_block, elsewhere
/// input_gap (over input_block's length); nothing is written when the two inputs' lengths
/// differ. 1.
double eval_checker_board(Args args, EvalStatus&) {
    const ArgValue& x = args[0];
    const ArgValue& block = args[1];
    const ArgValue& gap = args[2];
    const ArgValue& out = args[3];
    const ArgValue& in_block = args[4];
    const ArgValue& in_gap = args[5];
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
        const double cell = at(gap, i) + at(block, i);
        const double lmin = cell * std::floor(at(x, i) / cell);
        const double lmax = lmin + at(block, i);
        inside = inside && at(x, i) > lmin && at(x, i) < lmax;
    }
    if (in_block.length == in_gap.length) {
        for (int i = 0; i < in_block.length; ++i) {
            put(out, i, inside ? in_block.data[i] : in_gap.data[i]);
        }
    }
    return 1.0;
}

// ---- (d) noise ------------------------------------------------------------------------------

/// Gardner's series at (x, y, z) (hfA_noiseg.c, and pattern.h's Noise, which has it with the
/// arguments in the order x, y, z, phase, freq): a product of three terms of magnitude at most
/// 2.17/1.17 mapped onto [0, 1].
double gardner_noise(double x, double y, double z, double freq, double phase) {
    const double a1 = 1.0;
    const double a2x = freq * x;
    const double a2y = freq * y;
    const double a2z = freq * z;
    const double sx = std::sin(a2x);
    const double sy = std::sin(a2y);
    const double sz = std::sin(a2z);
    const double a1d = a1 / 1.17;
    const double sx2 = a1d * std::sin(a2x / 1.35 + phase * sz);
    const double sy2 = a1d * std::sin(a2y / 1.35 + phase * sx);
    const double sz2 = a1d * std::sin(a2z / 1.35 + phase * sy);
    const double product = (a1 * sx + sx2) * (a1 * sy + sy2) * (a1 * sz + sz2);
    const double c = 2.17 / 1.17;
    const double c_min = std::pow(-a1 * c, 3);
    const double c_max = -c_min;
    return (product - c_min) / (c_max - c_min);
}

/// hfA_NoiseG(x, freq, phase): Gardner's series at x[1..3].
double eval_noise_g(Args args, EvalStatus&) {
    return gardner_noise(at(args[0], 0), at(args[0], 1), at(args[0], 2), args[1].real,
                         args[2].real);
}

/// One coordinate's place in perlin.h's lattice (its setup_perlin): t = v + 4096, the cell
/// (int)t & 255 and its neighbour, and r0 = t - (int)t, r1 = r0 - 1. For t < 0 the truncation
/// makes r0 negative, and beyond int (NaN too) (int)t is INT_MIN: both as in the reference.
struct LatticeCoordinate {
    int cell;
    int next;
    double r0;
    double r1;
};

LatticeCoordinate lattice_coordinate(double v) {
    const double t = v + 4096.0;
    const int whole = reference_int(t);
    const int cell = whole & (k_perlin_size - 1);
    const double r0 = t - whole;
    return {cell, (cell + 1) & (k_perlin_size - 1), r0, r0 - 1.0};
}

/// perlin.h's p[k] for every k it reads (0 .. 2B - 1): its second half repeats the first.
int permuted(int k) {
    return perlin_tables().permutation[static_cast<std::size_t>(k & (k_perlin_size - 1))];
}

/// perlin.h's at3: the gradient of lattice point `k` dotted with (rx, ry, rz).
double gradient_dot(int k, double rx, double ry, double rz) {
    const std::array<float, 3>& q =
        perlin_tables().gradient[static_cast<std::size_t>(k & (k_perlin_size - 1))];
    return rx * q[0] + ry * q[1] + rz * q[2];
}

double s_curve(double t) { return t * t * (3.0 - 2.0 * t); }

double lerp(double t, double a, double b) { return a + t * (b - a); }

/// perlin.h's noise3 at (x, y, z), operation for operation.
double perlin_noise3(double x, double y, double z) {
    const LatticeCoordinate lx = lattice_coordinate(x);
    const LatticeCoordinate ly = lattice_coordinate(y);
    const LatticeCoordinate lz = lattice_coordinate(z);
    const int i = permuted(lx.cell);
    const int j = permuted(lx.next);
    const int b00 = permuted(i + ly.cell);
    const int b10 = permuted(j + ly.cell);
    const int b01 = permuted(i + ly.next);
    const int b11 = permuted(j + ly.next);
    const double t = s_curve(lx.r0);
    const double sy = s_curve(ly.r0);
    const double sz = s_curve(lz.r0);
    const auto face = [&](int bz, double rz) {
        const double a = lerp(t, gradient_dot(b00 + bz, lx.r0, ly.r0, rz),
                              gradient_dot(b10 + bz, lx.r1, ly.r0, rz));
        const double b = lerp(t, gradient_dot(b01 + bz, lx.r0, ly.r1, rz),
                              gradient_dot(b11 + bz, lx.r1, ly.r1, rz));
        return lerp(sy, a, b);
    };
    const double c = face(lz.cell, lz.r0);
    const double d = face(lz.next, lz.r1);
    return lerp(sz, c, d);
}

/// hfA_NoiseP(x): noise3 at x[1..3].
double eval_noise_p(Args args, EvalStatus&) {
    return perlin_noise3(at(args[0], 0), at(args[0], 1), at(args[0], 2));
}

/// hfA_Turbulence(x, freq): the sum of |2 noise3(freq x) - 1| / freq while freq >= 1, halving
/// freq each time (0 for freq < 1). The reference never returns for freq = +inf; hfsketch gives
/// NaN there, what the sum's terms (noise3 at infinite or NaN points) would make of it.
double eval_turbulence(Args args, EvalStatus&) {
    double freq = args[1].real;
    if (freq == std::numeric_limits<double>::infinity()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const double x = at(args[0], 0);
    const double y = at(args[0], 1);
    const double z = at(args[0], 2);
    double t = 0.0;
    for (; freq >= 1.0; freq /= 2) {
        t += std::abs(2 * perlin_noise3(x * freq, y * freq, z * freq) - 1.0) / freq;
    }
    return t;
}

// ---- (e) patterns ----------------------------------------------------------------------------

/// pattern.h's cycle: (1 + sin(2 pi i / 1000)) / 2 for i = (int)(1000 frac(value)).
double cycle(double value) {
    const int i = reference_int((value - std::floor(value)) * 1000.0);
    return (1.0 + std::sin(static_cast<double>(i) * 2.0 * std::numbers::pi / 1000.0)) / 2.0;
}

/// pattern.h's Crackles: Gardner's series at three mixtures of the coordinates, cycled.
double crackles_pattern(double x, double y, double z, double freq) {
    const double phase = (std::sqrt(x * x) + std::sqrt(y * y) + std::sqrt(z * z)) / 3.0;
    const double noise_x = -1 + (gardner_noise(x, x, z, freq, phase) * 2.0);
    const double noise_y = -1 + (gardner_noise(y, y, x, freq, phase) * 2.0);
    const double noise_z = -1 + (gardner_noise(z, z, y, freq, phase) * 2.0);
    return cycle(noise_x + noise_y + noise_z);
}

/// pattern.h's ConcentriqueCircle: the distance to the origin modulo 1.
double circles_pattern(double x, double y, double z) {
    return std::fmod(std::sqrt(x * x + y * y + z * z), 1.0);
}

/// The table look-up of hfA_Crackles and hfA_Circles: first input_attr[n_keys] = 1.1 (the
/// reference's one element past the attributes, dropped past input_attr's end), then for each
/// i with key[i] <= noise < key[i+1] output = entry i of output's length. `first_only`: stop at
/// the first such i (hfA_Circles); hfA_Crackles goes on, so the last one wins. The keys and
/// entries are read at each step, as the reference does (they may be the output itself).
void write_pattern_entry(Args args, double noise, int out_index, int entries_index, int keys_index,
                         bool first_only) {
    const ArgValue& out = args[static_cast<std::size_t>(out_index)];
    const ArgValue& entries = args[static_cast<std::size_t>(entries_index)];
    const ArgValue& keys = args[static_cast<std::size_t>(keys_index)];
    const long width = out.length;
    put(entries, keys.length, 1.0 + 0.1);
    for (long i = 0; i + 1 < keys.length; ++i) {
        if (noise >= keys.data[i] && noise < keys.data[i + 1]) {
            for (long j = 0; j < width; ++j) {
                out.data[j] = at(entries, width * i + j);
            }
            if (first_only) {
                return;
            }
        }
    }
}

/// hfA_Crackles(x, output, freq, input_attr, input_map): output = the entry of input_attr whose
/// band of input_map holds the crackles pattern at x[1..3]; 1.
double eval_crackles(Args args, EvalStatus&) {
    const double noise =
        crackles_pattern(at(args[0], 0), at(args[0], 1), at(args[0], 2), args[2].real);
    write_pattern_entry(args, noise, 1, 3, 4, false);
    return 1.0;
}

/// hfA_Circles(x, output, input_attr, input_map): as hfA_Crackles with the concentric circles
/// pattern, the first band that holds it; 1.
double eval_circles(Args args, EvalStatus&) {
    const double noise = circles_pattern(at(args[0], 0), at(args[0], 1), at(args[0], 2));
    write_pattern_entry(args, noise, 1, 2, 3, true);
    return 1.0;
}

// ---- interval forms (docs/interval.md) -----------------------------------------------------

/// True when every real argument and every array element is a single number.
bool all_points(IntervalArgs args) {
    for (const IntervalArg& arg : args) {
        if (arg.data == nullptr && !iv::is_point(arg.real)) {
            return false;
        }
        for (int i = 0; i < arg.length; ++i) {
            if (!iv::is_point(arg.data[i])) {
                return false;
            }
        }
    }
    return true;
}

/// The point form at single-number arguments: its value, and what it writes into the arrays
/// `written` (only those are stored back: an array passed twice must keep the written values).
Interval at_points(IntervalArgs args, CpuImpl cpu, std::initializer_list<int> written = {}) {
    std::vector<std::vector<double>> arrays(args.size());
    std::vector<ArgValue> values(args.size());
    for (std::size_t k = 0; k < args.size(); ++k) {
        if (args[k].data == nullptr) {
            values[k].real = args[k].real.lo;
            continue;
        }
        for (int i = 0; i < args[k].length; ++i) {
            arrays[k].push_back(args[k].data[i].lo);
        }
        values[k] = {0.0, arrays[k].data(), args[k].length};
    }
    EvalStatus status;
    const double v = cpu(values, status);
    for (const int w_index : written) {
        const auto k = static_cast<std::size_t>(w_index);
        for (int i = 0; i < args[k].length; ++i) {
            const double w = arrays[k][static_cast<std::size_t>(i)];
            args[k].data[i] = w == w ? iv::point(w) : k_unknown_interval;
        }
    }
    return v == v ? iv::point(v) : k_unknown_interval;
}

/// Every element of an array argument the function may write: anything.
void forget(const IntervalArg& array) {
    for (int i = 0; i < array.length; ++i) {
        array.data[i] = k_unknown_interval;
    }
}

/// a / b as the C division (no EPS rule): unknown when b may be 0.
Interval plain_divide(Interval a, Interval b) {
    if (!(b.lo > 0.0 || b.hi < 0.0)) {
        return k_unknown_interval;
    }
    const double q[] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    Interval r{q[0], q[0]};
    for (const double v : q) {
        if (v != v) {
            return k_unknown_interval;
        }
        r = {std::min(r.lo, v), std::max(r.hi, v)};
    }
    return iv::widen(r);
}

/// The interval form of a function that returns 1 and writes into the arrays `written`.
template <CpuImpl cpu, int... written> Interval iv_one(IntervalArgs args, IntervalStatus&) {
    if (all_points(args)) {
        return at_points(args, cpu, {written...});
    }
    (forget(args[written]), ...);
    return iv::point(1.0);
}

/// hfA_Lerp's t over intervals; with `cubic`, hfA_Cerp's t^2 (3 - 2t).
template <bool cubic> Interval iv_lerp(IntervalArgs args, IntervalStatus&) {
    if (all_points(args)) {
        return at_points(args, cubic ? eval_cerp : eval_lerp, {0});
    }
    forget(args[0]);
    const Interval t =
        plain_divide(iv::sub(args[3].real, args[4].real), iv::sub(args[5].real, args[4].real));
    if (!cubic) {
        return t;
    }
    if (!(std::isfinite(t.lo) && std::isfinite(t.hi))) {
        return k_unknown_interval;
    }
    return iv::mul(iv::square(t), iv::sub(iv::point(3.0), iv::mul(iv::point(2.0), t)));
}

/// Clamp: one of f, a, b; monotone in each when a <= b always.
Interval iv_clamp(IntervalArgs args, IntervalStatus&) {
    if (all_points(args)) {
        return at_points(args, eval_clamp);
    }
    const Interval f = args[0].real;
    const Interval a = args[1].real;
    const Interval b = args[2].real;
    if (a.hi <= b.lo) {
        return {std::min(std::max(f.lo, a.lo), b.lo), std::min(std::max(f.hi, a.hi), b.hi)};
    }
    return iv::hull(f, iv::hull(a, b));
}

Interval iv_floor(IntervalArgs args, IntervalStatus&) {
    const Interval a = args[0].real;
    if (iv::is_point(a)) {
        return iv::point(reference_int(a.lo));
    }
    // (int) is monotone where it fits an int; outside it gives INT_MIN.
    if (a.lo > -2147483649.0 && a.hi < 2147483648.0) {
        return {static_cast<double>(reference_int(a.lo)), static_cast<double>(reference_int(a.hi))};
    }
    const double hi = a.hi < -2147483648.0 ? INT_MIN : std::trunc(std::min(a.hi, 2147483647.0));
    return {static_cast<double>(INT_MIN), hi};
}

/// A 0-or-1 function: the point value where the arguments are numbers, else [0, 1].
template <CpuImpl cpu> Interval iv_zero_one(IntervalArgs args, IntervalStatus&) {
    return all_points(args) ? at_points(args, cpu) : Interval{0.0, 1.0};
}

Interval iv_modulo(IntervalArgs args, IntervalStatus&) {
    if (all_points(args)) {
        return at_points(args, eval_modulo);
    }
    // |a - n b| < |b| where n fits an int; the added b doubles that. b = 0 gives a back, and an n
    // that does not fit an int anything.
    const Interval b = args[1].real;
    const Interval a = args[0].real;
    const double m = std::max(std::abs(b.lo), std::abs(b.hi));
    const Interval q = plain_divide(a, b);
    if (!(q.lo > -2147483648.0 && q.hi < 2147483647.0)) {
        return k_unknown_interval;
    }
    // a - n b rounds in units of a's magnitude, not b's.
    const double a_magnitude = std::max(std::abs(a.lo), std::abs(a.hi));
    return iv::widen({-2.0 * m, 2.0 * m}, std::max(2.0 * m, a_magnitude));
}

Interval iv_wave(IntervalArgs args, IntervalStatus&) {
    if (all_points(args)) {
        return at_points(args, eval_wave);
    }
    const Interval bounds = iv::hull(args[1].real, args[2].real);
    return iv::widen(bounds, std::max(std::abs(bounds.lo), std::abs(bounds.hi)));
}

Interval iv_union(IntervalArgs args, IntervalStatus& status) {
    if (all_points(args)) {
        return at_points(args, eval_union, {2});
    }
    forget(args[2]);
    const Interval f1 = args[0].real;
    const Interval f2 = args[1].real;
    return iv::add(iv::add(f1, f2), iv::sqrt(iv::add(iv::square(f1), iv::square(f2)), status));
}

/// hfA_NoiseG: in [0, 1] (each factor is at most 2.17/1.17 in magnitude) up to rounding.
Interval iv_noise_g(IntervalArgs args, IntervalStatus&) {
    if (all_points(args)) {
        return at_points(args, eval_noise_g);
    }
    return iv::widen({0.0, 1.0}, 1.0);
}

/// Whether noise3 stays within its lattice's ordinary cells at every x[1..3] allowed: t = v +
/// 4096 >= 0 and within int, so that each r0 is in [0, 1).
bool in_noise_cells(const IntervalArg& x) {
    for (int i = 0; i < 3; ++i) {
        const Interval v = i < x.length ? x.data[i] : iv::point(0.0);
        if (!(v.lo >= -4096.0 && v.hi < 2147479552.0)) {
            return false;
        }
    }
    return true;
}

/// A bound of |noise3| there: it mixes (with weights >= 0 that sum to 1) dot products of unit
/// gradients (float-rounded, so up to 1 + 2^-23 long) with offsets of length at most sqrt(3).
constexpr double k_noise3_bound = 1.75;

Interval iv_noise_p(IntervalArgs args, IntervalStatus&) {
    if (all_points(args)) {
        return at_points(args, eval_noise_p);
    }
    return in_noise_cells(args[0]) ? Interval{-k_noise3_bound, k_noise3_bound} : k_unknown_interval;
}

/// hfA_Turbulence: 0 where freq < 1 (or NaN); else each term is at most (2 bound + 1) / freq, and
/// the 1 / freq over the halvings down to [1, 2) sum to less than 2.
Interval iv_turbulence(IntervalArgs args, IntervalStatus&) {
    if (all_points(args)) {
        return at_points(args, eval_turbulence);
    }
    const Interval freq = args[1].real;
    if (!(freq.hi >= 1.0)) {
        return iv::point(0.0); // NaN too: NaN >= 1 is false
    }
    if (!(freq.hi < k_inf) || !in_noise_cells(args[0])) {
        return k_unknown_interval;
    }
    return {0.0, 2.0 * (2.0 * k_noise3_bound + 1.0)};
}

/// An array argument of any length that the function only reads.
constexpr ParamSpec k_array{ArgKind::Array, {.any = true}};
/// An array argument of any length that the reference writes into (an output of attributes;
/// hfA_Crackles and hfA_Circles also write one element past the attributes they read).
constexpr ParamSpec k_output{ArgKind::Array, {.any = true}, true};

// Parameter lists in HyperFun order; the names are those of the reference's file headers.

/// (x, borne1, borne2, freq): `x` is a coordinate value here.
constexpr ParamSpec k_wave[] = {k_real, k_real, k_real, k_real};
/// (x, block_size, gap_size, output, input_block, input_gap)
constexpr ParamSpec k_checker_board[] = {k_array, k_array, k_array, k_output, k_array, k_array};
/// (f1, f2, output, input1, input2, operator)
constexpr ParamSpec k_union[] = {k_real, k_real, k_output, k_array, k_array, k_real};
/// (x, output, freq, input_attr, input_map)
constexpr ParamSpec k_crackles[] = {k_array, k_output, k_real, k_output, k_array};
/// (x, output, input_attr, input_map)
constexpr ParamSpec k_circles[] = {k_array, k_output, k_output, k_array};
/// (x, freq, phase)
constexpr ParamSpec k_noise_g[] = {k_array, k_real, k_real};
/// (x)
constexpr ParamSpec k_noise_p[] = {k_array};
/// (x, freq)
constexpr ParamSpec k_turbulence[] = {k_array, k_real};
/// (f, s, r, g, b): the reference sets s[1..3] = r, g, b where f >= 0.
constexpr ParamSpec k_set_color[] = {k_real, k_output, k_real, k_real, k_real};
/// (f, s, s1)
constexpr ParamSpec k_set_attributes[] = {k_real, k_output, k_array};
/// (s, s1, s2, f, fmin, fmax)
constexpr ParamSpec k_lerp[] = {k_output, k_array, k_array, k_real, k_real, k_real};
/// (f, a, b); also hfA_Pulse.
constexpr ParamSpec k_three_reals[] = {k_real, k_real, k_real};
/// (a)
constexpr ParamSpec k_one_real[] = {k_real};
/// (f, a); also hfA_Modulo (a, b).
constexpr ParamSpec k_two_reals[] = {k_real, k_real};
/// (t, output, input_attr, input_map)
constexpr ParamSpec k_look_up_table[] = {k_real, k_output, k_array, k_array};
/// (s, knots, x, xmin, xmax)
constexpr ParamSpec k_spline[] = {k_output, k_array, k_real, k_real, k_real};
/// (input, output): hfA_RGBToHSV and hfA_HSVToRGB.
constexpr ParamSpec k_convert[] = {k_array, k_output};

constexpr BuiltinGroup k_group = BuiltinGroup::Attribute;
/// The GLSL helpers of noise3: its generated tables, then the function.
constexpr std::string_view k_perlin_files = "perlin_tables.glsl,perlin.glsl";

// hfA_SmoothStep is registered with arity 6 but only three kinds, so no call of it parses in
// the reference; its code reads (f, a, b) as hfA_Clamp's does, which is the signature used here.
constexpr Builtin k_rows[] = {
    {"hfa_wave", "hfA_Wave", k_group, k_wave, eval_wave, "hf_a_wave", "a_wave.glsl", "", iv_wave,
     "iv_a_wave.glsl", ""},
    {"hfa_checkerboard", "hfA_CheckerBoard", k_group, k_checker_board, eval_checker_board,
     "hf_a_checkerboard", "a_checker_board.glsl", "", (iv_one<eval_checker_board, 3>),
     "iv_a_checker_board.glsl", ""},
    {"hfa_union", "hfA_Union", k_group, k_union, eval_union, "hf_a_union", "a_union.glsl", "",
     iv_union, "iv_a_union.glsl", ""},
    {"hfa_crackles", "hfA_Crackles", k_group, k_crackles, eval_crackles, "hf_a_crackles",
     "a_crackles.glsl", "a_gardner_noise.glsl", (iv_one<eval_crackles, 1, 3>), "iv_a_crackles.glsl",
     ""},
    {"hfa_circles", "hfA_Circles", k_group, k_circles, eval_circles, "hf_a_circles",
     "a_circles.glsl", "", (iv_one<eval_circles, 1, 2>), "iv_a_circles.glsl", ""},
    {"hfa_noiseg", "hfA_NoiseG", k_group, k_noise_g, eval_noise_g, "hf_a_noiseg", "a_noise_g.glsl",
     "a_gardner_noise.glsl", iv_noise_g, "iv_a_noise_g.glsl", ""},
    {"hfa_noisep", "hfA_NoiseP", k_group, k_noise_p, eval_noise_p, "hf_a_noisep", "a_noise_p.glsl",
     k_perlin_files, iv_noise_p, "iv_a_noise_p.glsl", ""},
    {"hfa_turbulence", "hfA_Turbulence", k_group, k_turbulence, eval_turbulence, "hf_a_turbulence",
     "a_turbulence.glsl", k_perlin_files, iv_turbulence, "iv_a_turbulence.glsl", ""},
    {"hfa_setcolor", "hfA_SetColor", k_group, k_set_color, eval_set_color, "hf_a_setcolor",
     "a_set_color.glsl", "", (iv_one<eval_set_color, 1>), "iv_a_set_color.glsl", ""},
    {"hfa_setattributes", "hfA_SetAttributes", k_group, k_set_attributes, eval_set_attributes,
     "hf_a_setattributes", "a_set_attributes.glsl", "", (iv_one<eval_set_attributes, 1>),
     "iv_a_set_attributes.glsl", ""},
    {"hfa_lerp", "hfA_Lerp", k_group, k_lerp, eval_lerp, "hf_a_lerp", "a_lerp.glsl", "",
     iv_lerp<false>, "iv_a_lerp.glsl", ""},
    {"hfa_cerp", "hfA_Cerp", k_group, k_lerp, eval_cerp, "hf_a_cerp", "a_cerp.glsl", "",
     iv_lerp<true>, "iv_a_cerp.glsl", ""},
    {"hfa_clamp", "hfA_Clamp", k_group, k_three_reals, eval_clamp, "hf_a_clamp", "a_clamp.glsl", "",
     iv_clamp, "iv_a_clamp.glsl", ""},
    {"hfa_floor", "hfA_Floor", k_group, k_one_real, eval_floor, "hf_a_floor", "a_floor.glsl", "",
     iv_floor, "iv_a_floor.glsl", ""},
    {"hfa_pulse", "hfA_Pulse", k_group, k_three_reals, eval_pulse, "hf_a_pulse", "a_pulse.glsl", "",
     iv_zero_one<eval_pulse>, "iv_a_pulse.glsl", ""},
    {"hfa_lookuptable", "hfA_LookUpTable", k_group, k_look_up_table, eval_look_up_table,
     "hf_a_lookuptable", "a_look_up_table.glsl", "", (iv_one<eval_look_up_table, 1>),
     "iv_a_look_up_table.glsl", ""},
    {"hfa_smoothlookuptable", "hfA_SmoothLookUpTable", k_group, k_look_up_table,
     eval_smooth_look_up_table, "hf_a_smoothlookuptable", "a_smooth_look_up_table.glsl", "",
     (iv_one<eval_smooth_look_up_table, 1>), "iv_a_smooth_look_up_table.glsl", ""},
    {"hfa_step", "hfA_Step", k_group, k_two_reals, eval_step, "hf_a_step", "a_step.glsl", "",
     iv_zero_one<eval_step>, "iv_a_step.glsl", ""},
    {"hfa_smoothstep", "hfA_SmoothStep", k_group, k_three_reals, eval_smooth_step,
     "hf_a_smoothstep", "a_smooth_step.glsl", "", iv_zero_one<eval_smooth_step>,
     "iv_a_smooth_step.glsl", ""},
    {"hfa_modulo", "hfA_Modulo", k_group, k_two_reals, eval_modulo, "hf_a_modulo", "a_modulo.glsl",
     "", iv_modulo, "iv_a_modulo.glsl", ""},
    {"hfa_spline", "hfA_Spline", k_group, k_spline, eval_spline, "hf_a_spline", "a_spline.glsl", "",
     (iv_one<eval_spline, 0>), "iv_a_spline.glsl", ""},
    {"hfa_rgbtohsv", "hfA_RGBToHSV", k_group, k_convert, eval_rgb_to_hsv, "hf_a_rgbtohsv",
     "a_rgb_to_hsv.glsl", "", (iv_one<eval_rgb_to_hsv, 1>), "iv_a_rgb_to_hsv.glsl", ""},
    {"hfa_hsvtorgb", "hfA_HSVToRGB", k_group, k_convert, eval_hsv_to_rgb, "hf_a_hsvtorgb",
     "a_hsv_to_rgb.glsl", "", (iv_one<eval_hsv_to_rgb, 1>), "iv_a_hsv_to_rgb.glsl", ""},
};

} // namespace

std::span<const Builtin> attribute_builtins() { return k_rows; }

} // namespace hf
