// Prelude of hf_model_interval (docs/interval.md): intervals are vec2(lo, hi). Emitted after
// core.glsl in every generated shader. Twin: hf2glsl/interval.cpp (the CPU forms, in double).
//
// Widening: hf_model_interval widens the box itself by one step, so a single number (lo == hi)
// is always a constant (numbers, u_a, loop counters, what is computed from them alone); an
// operation on two constants gives the number the same float operation gives, unwidened. Any
// other bound is moved outward by HF_IV_REL times the magnitude of its operands (8 float ulps)
// plus HF_IV_TINY, which covers the rounding of the operation, flushed denormals, GLSL's
// built-ins that are not exactly monotone and the multiply-adds the driver fuses differently in
// hf_model and here (a constant that hf_model computes one rounding apart is covered by the
// widening of the first operation that combines it with the box). Functions with looser precision
// (exp, log, sin, cos, ...) widen by more (iv_math.glsl). Bounds stay finite (hf_iv_out).

const float HF_IV_REL = 9.5367431640625e-7; // 2^-20
const float HF_IV_TINY = 1e-36;
const float HF_FLT_MAX = 3.40282347e38;
// hf_model_interval reports a bound beyond this as infinite: an infinite constant (exp(1000))
// is HF_FLT_MAX here, so its multiples are huge but finite, where hf_model's are infinite.
const float HF_IV_HUGE = 1e30;

// Set when the interval evaluation knows nothing (a condition or index that differs within the
// box, a function without interval form); hf_model_interval then returns hf_interval_unknown().
// hf_failed set by an interval form means that every point of the box fails.
bool hf_gave_up;

void hf_give_up() {
    hf_gave_up = true;
}

float hf_inf() {
    return uintBitsToFloat(0x7f800000u);
}

// NaN test on the bits, which no float optimisation can remove.
bool hf_is_nan(float v) {
    return (floatBitsToUint(v) & 0x7fffffffu) > 0x7f800000u;
}

// The interval that says nothing, as the operations represent it (finite bounds); the value of
// hf_model_interval is then (-inf, +inf).
vec2 hf_interval_unknown() {
    return vec2(-HF_FLT_MAX, HF_FLT_MAX);
}

// A function without interval form: the evaluation gives up.
vec2 hf_iv_no_form() {
    hf_give_up();
    return hf_interval_unknown();
}

// The bounds of r moved outward by m * HF_IV_REL + HF_IV_TINY (m per bound; not for an exact
// result) and kept within [-HF_FLT_MAX, HF_FLT_MAX]. Every interval operation ends here, so
// bounds are always finite: -inf and +inf are represented by -HF_FLT_MAX and HF_FLT_MAX, and no
// operation on finite bounds gives NaN (finite + finite, finite * finite and finite / finite
// with |divisor| >= EPS never do). Branch-free and short: the shader's size (llvmpipe's compile
// time) grows with this function's.
vec2 hf_iv_out(vec2 r, vec2 m, bool exact) {
    // A finite step: r -+ step is then never NaN (r is finite or an overflow to +-inf).
    vec2 step = exact ? vec2(0.0) : min(m, vec2(HF_FLT_MAX)) * HF_IV_REL + HF_IV_TINY;
    return clamp(vec2(r.x - step.x, r.y + step.y), vec2(-HF_FLT_MAX), vec2(HF_FLT_MAX));
}

// Lower bound `v` moved down by m HF_IV_REL + HF_IV_TINY.
float hf_iv_lo(float v, float m) {
    return hf_iv_out(vec2(v, 0.0), vec2(m, 0.0), false).x;
}

// Upper bound `v` moved up by m HF_IV_REL + HF_IV_TINY.
float hf_iv_hi(float v, float m) {
    return hf_iv_out(vec2(0.0, v), vec2(0.0, m), false).y;
}

// Both bounds widened by `m`.
vec2 hf_iv_widen_by(vec2 a, float m) {
    return hf_iv_out(a, vec2(m), false);
}

// Each bound widened by its own magnitude.
vec2 hf_iv_widen(vec2 a) {
    return hf_iv_out(a, abs(a), false);
}

bool hf_iv_is_point(vec2 a) {
    return a.x == a.y;
}

// The result of an operation on single numbers (unknown for NaN).
vec2 hf_iv_exact(float v) {
    return hf_iv_out(vec2(v), vec2(0.0), true);
}

vec2 hf_iv_hull(vec2 a, vec2 b) {
    return vec2(min(a.x, b.x), max(a.y, b.y));
}

// Smallest and largest of four bounds, widened by their magnitude unless `exact`.
vec2 hf_iv_corners4(vec4 c, bool exact) {
    vec2 r = vec2(min(min(c.x, c.y), min(c.z, c.w)), max(max(c.x, c.y), max(c.z, c.w)));
    return hf_iv_out(r, abs(r), exact);
}

// Smallest and largest of four bounds, unwidened.
vec2 hf_iv_corners(float p, float q, float r, float s) {
    return vec2(min(min(p, q), min(r, s)), max(max(p, q), max(r, s)));
}

vec2 hf_iv_neg(vec2 a) {
    return vec2(-a.y, -a.x);
}

// An operation on two single numbers is exact (the same float operation as hf_model's).
bool hf_iv_both_points(vec2 a, vec2 b) {
    return a.x == a.y && b.x == b.y;
}

vec2 hf_iv_add(vec2 a, vec2 b) {
    return hf_iv_out(a + b, abs(a) + abs(b), hf_iv_both_points(a, b));
}

vec2 hf_iv_sub(vec2 a, vec2 b) {
    return hf_iv_out(a - b.yx, abs(a) + abs(b.yx), hf_iv_both_points(a, b));
}

vec2 hf_iv_mul(vec2 a, vec2 b) {
    return hf_iv_corners4(a.xxyy * b.xyxy, hf_iv_both_points(a, b));
}

// a * a: [0, max^2] across 0; never below 0.
vec2 hf_iv_square(vec2 a) {
    vec2 q = a * a;
    vec2 r = a.x >= 0.0 ? q : (a.y <= 0.0 ? q.yx : vec2(0.0, max(q.x, q.y)));
    r = hf_iv_out(r, r, hf_iv_is_point(a));
    return vec2(max(r.x, 0.0), r.y);
}

// a / b for b of one sign, |b| >= EPS.
vec2 hf_iv_divide_one_sign(vec2 a, vec2 b) {
    return hf_iv_corners4(a.xxyy / b.xyxy, hf_iv_both_points(a, b));
}

// a / b over the points with |b| >= EPS (the others fail); fails when there are none.
vec2 hf_iv_divide(vec2 a, vec2 b) {
    bool negative = b.x <= -HF_EPS;
    bool positive = b.y >= HF_EPS;
    if (!negative && !positive) {
        hf_fail();
        return vec2(0.0);
    }
    if (negative && positive) {
        return hf_iv_hull(hf_iv_divide_one_sign(a, vec2(b.x, -HF_EPS)),
                          hf_iv_divide_one_sign(a, vec2(HF_EPS, b.y)));
    }
    return negative ? hf_iv_divide_one_sign(a, vec2(b.x, min(b.y, -HF_EPS)))
                    : hf_iv_divide_one_sign(a, vec2(max(b.x, HF_EPS), b.y));
}

// hf_power(v, e) for |v| >= EPS without a loop (hf_whole_power's loop, inlined at every bound,
// made shaders with a few powers take minutes to compile): small whole exponents by products, as
// hf_whole_power multiplies, larger ones and real exponents through exp and log; `m` gets the
// magnitude the bound must be widened by. A negative whole power that underflows is +-inf here
// (hf_power fails there: such points do not count).
float hf_iv_power_at(float v, float e, bool whole, out float m) {
    if (!whole) {
        float l = log(v);
        float r = exp(e * l);
        m = abs(r) * (8.0 + 2.0 * abs(e * l));
        return r;
    }
    float n = hf_round_half_up(abs(e));
    float a = abs(v);
    float r = 1.0;
    if (n <= 4.0) {
        r = n == 0.0 ? 1.0 : n == 1.0 ? a : n == 2.0 ? a * a : n == 3.0 ? a * (a * a)
                                                                      : (a * a) * (a * a);
        m = abs(r) * 16.0;
    } else {
        float l = log2(a);
        r = exp2(n * l);
        m = abs(r) * (8.0 + 2.0 * abs(n * l));
    }
    if (e < 0.0) {
        // The reciprocal keeps the relative error and adds its own.
        float relative = m / max(abs(r), 1e-30);
        r = 1.0 / r;
        m = abs(r) * (relative + 4.0);
    }
    return (v < 0.0 && n - 2.0 * floor(0.5 * n) > 0.5) ? -r : r;
}

// hf_power over [lo, hi] (one sign, |v| >= EPS), where it is monotone, e a single number;
// `exact` when it is hf_power's value (a single number, the same operations).
vec2 hf_iv_power_one_sign(float lo, float hi, float e, bool whole, bool exact) {
    float m_lo;
    float m_hi;
    float at_lo = hf_iv_power_at(lo, e, whole, m_lo);
    float at_hi = hf_iv_power_at(hi, e, whole, m_hi);
    vec2 r = hf_iv_corners(at_lo, at_hi, at_lo, at_hi);
    return hf_iv_out(r, vec2(max(m_lo, m_hi)), exact);
}

// a ^ b; gives up unless b is a single number. A constant a gives hf_power's value for a real
// exponent or a whole one up to 4 (the same operations as hf_whole_power), else a value widened
// by its rounding.
vec2 hf_iv_power(vec2 a, vec2 b) {
    if (!hf_iv_is_point(b)) {
        return hf_iv_no_form();
    }
    float e = b.x;
    bool whole = e - floor(e) < HF_EPS;
    bool exact = hf_iv_is_point(a) && (!whole || hf_round_half_up(abs(e)) <= 4.0);
    // Branch-free (llvmpipe took minutes to compile a few dozen powers with branches): each
    // part is computed and kept when it exists.
    bool zero = a.x < HF_EPS && a.y > -HF_EPS && e > HF_EPS;
    bool positive = a.y >= HF_EPS;
    bool negative = a.x <= -HF_EPS && whole;
    vec2 on_positive = hf_iv_power_one_sign(max(a.x, HF_EPS), max(a.y, HF_EPS), e, whole, exact);
    vec2 on_negative = hf_iv_power_one_sign(min(a.x, -HF_EPS), min(a.y, -HF_EPS), e, whole, exact);
    vec2 r = zero ? vec2(0.0) : vec2(HF_FLT_MAX, -HF_FLT_MAX);
    r = positive ? hf_iv_hull(r, on_positive) : r;
    r = negative ? hf_iv_hull(r, on_negative) : r;
    if (!zero && !positive && !negative) {
        hf_fail();
    }
    return r;
}

// The R-functions are monotone non-decreasing in both arguments.
vec2 hf_iv_set_union(vec2 f1, vec2 f2) {
    if (hf_iv_is_point(f1) && hf_iv_is_point(f2)) {
        return hf_iv_exact(hf_set_union(f1.x, f2.x));
    }
    return hf_iv_widen_by(vec2(hf_set_union(f1.x, f2.x), hf_set_union(f1.y, f2.y)),
                          4.0 * max(max(abs(f1.x), abs(f1.y)), max(abs(f2.x), abs(f2.y))));
}

vec2 hf_iv_set_intersection(vec2 f1, vec2 f2) {
    if (hf_iv_is_point(f1) && hf_iv_is_point(f2)) {
        return hf_iv_exact(hf_set_intersection(f1.x, f2.x));
    }
    return hf_iv_widen_by(vec2(hf_set_intersection(f1.x, f2.x), hf_set_intersection(f1.y, f2.y)),
                          4.0 * max(max(abs(f1.x), abs(f1.y)), max(abs(f2.x), abs(f2.y))));
}

vec2 hf_iv_set_subtraction(vec2 f1, vec2 f2) {
    return hf_iv_set_intersection(f1, hf_iv_neg(f2));
}

vec2 hf_iv_max(vec2 a, vec2 b) {
    return vec2(a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y);
}

vec2 hf_iv_min(vec2 a, vec2 b) {
    return vec2(a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y);
}

vec2 hf_iv_abs(vec2 a) {
    if (a.x >= 0.0) {
        return a;
    }
    if (a.y <= 0.0) {
        return hf_iv_neg(a);
    }
    return vec2(0.0, max(-a.x, a.y));
}

vec2 hf_iv_sqrt(vec2 a) {
    if (a.y < 0.0) {
        hf_fail();
        return vec2(0.0);
    }
    if (hf_iv_is_point(a)) {
        return hf_iv_exact(sqrt(a.x));
    }
    vec2 r = vec2(sqrt(max(a.x, 0.0)), sqrt(a.y));
    return hf_iv_widen_by(r, 4.0 * r.y);
}

// exp: GLSL promises 3 + 2|x| ulps.
vec2 hf_iv_exp(vec2 a) {
    if (hf_iv_is_point(a)) {
        return hf_iv_exact(exp(a.x));
    }
    vec2 r = vec2(exp(a.x), exp(a.y));
    return vec2(hf_iv_lo(r.x, abs(r.x) * (1.0 + 0.25 * abs(a.x))),
                hf_iv_hi(r.y, abs(r.y) * (1.0 + 0.25 * abs(a.y))));
}

// Whether some x0 + 2 k pi lies in [lo, hi] (generous near the ends).
bool hf_iv_holds_phase(float lo, float hi, float x0) {
    float two_pi = 6.28318530717958648;
    float margin = 1e-5 * (abs(lo) + abs(hi) + 1.0);
    float k = ceil((lo - margin - x0) / two_pi);
    return x0 + k * two_pi <= hi + margin;
}

// sin (top = pi/2) or cos (top = 0) of the bounds `at` over [lo, hi], widened for the
// built-ins' absolute error; 1 and -1 where a maximum or minimum lies inside.
vec2 hf_iv_periodic(vec2 a, vec2 at, float top) {
    if (!(a.y - a.x < 6.28318530717958648)) {
        return vec2(-1.0 - 1e-5, 1.0 + 1e-5);
    }
    vec2 r = hf_iv_corners(at.x, at.y, at.x, at.y);
    float m = 16.0 + abs(a.x) + abs(a.y);
    r = vec2(hf_iv_lo(r.x, m), hf_iv_hi(r.y, m));
    if (hf_iv_holds_phase(a.x, a.y, top)) {
        r.y = max(r.y, 1.0 + 1e-5);
    }
    if (hf_iv_holds_phase(a.x, a.y, top + 3.14159265358979324)) {
        r.x = min(r.x, -1.0 - 1e-5);
    }
    return r;
}

vec2 hf_iv_sin(vec2 a) {
    if (hf_iv_is_point(a)) {
        return hf_iv_exact(sin(a.x));
    }
    return hf_iv_periodic(a, vec2(sin(a.x), sin(a.y)), 1.57079632679489662);
}

vec2 hf_iv_cos(vec2 a) {
    if (hf_iv_is_point(a)) {
        return hf_iv_exact(cos(a.x));
    }
    return hf_iv_periodic(a, vec2(cos(a.x), cos(a.y)), 0.0);
}

vec2 hf_iv_round_half_up(vec2 a) {
    return vec2(hf_round_half_up(a.x), hf_round_half_up(a.y));
}

// Truth of a condition value (|v| >= EPS): 1 for every point, 0 for none, -1 when it differs.
int hf_iv_truth(vec2 v) {
    if (v.x >= HF_EPS || v.y <= -HF_EPS) {
        return 1;
    }
    if (v.x > -HF_EPS && v.y < HF_EPS) {
        return 0;
    }
    return -1;
}

vec2 hf_iv_truth_value(int truth) {
    return truth < 0 ? vec2(0.0, 1.0) : vec2(truth > 0 ? 1.0 : 0.0);
}

// The truth of an if/while condition; gives up (and says false) when it differs within the box.
bool hf_iv_truthy(vec2 v) {
    int truth = hf_iv_truth(v);
    if (truth < 0) {
        hf_give_up();
    }
    return truth > 0;
}

vec2 hf_iv_not(vec2 v) {
    int truth = hf_iv_truth(v);
    return hf_iv_truth_value(truth < 0 ? -1 : 1 - truth);
}

vec2 hf_iv_and(vec2 a, vec2 b) {
    int l = hf_iv_truth(a);
    int r = hf_iv_truth(b);
    if (l == 0 || r == 0) {
        return vec2(0.0);
    }
    return hf_iv_truth_value(l < 0 || r < 0 ? -1 : 1);
}

vec2 hf_iv_or(vec2 a, vec2 b) {
    int l = hf_iv_truth(a);
    int r = hf_iv_truth(b);
    if (l == 1 || r == 1) {
        return vec2(1.0);
    }
    return hf_iv_truth_value(l < 0 || r < 0 ? -1 : 0);
}

vec2 hf_iv_less(vec2 a, vec2 b) {
    return hf_iv_truth_value(a.y < b.x ? 1 : (a.x >= b.y ? 0 : -1));
}

vec2 hf_iv_less_equal(vec2 a, vec2 b) {
    return hf_iv_truth_value(a.y <= b.x ? 1 : (a.x > b.y ? 0 : -1));
}

vec2 hf_iv_equal(vec2 a, vec2 b) {
    vec2 d = hf_iv_sub(a, b);
    if (d.x > -HF_EPS && d.y < HF_EPS) {
        return vec2(1.0);
    }
    return hf_iv_truth_value(d.x >= HF_EPS || d.y <= -HF_EPS ? 0 : -1);
}

vec2 hf_iv_not_equal(vec2 a, vec2 b) {
    vec2 e = hf_iv_equal(a, b);
    return vec2(1.0 - e.y, 1.0 - e.x);
}

// hf_index of an index interval: it must be one number for the whole box, else the evaluation
// gives up.
int hf_iv_index(vec2 e, int len) {
    vec2 r = hf_iv_round_half_up(e);
    if (r.x != r.y) {
        hf_give_up();
        return 0;
    }
    return hf_index(r.x, len);
}

// A read of a value that was never assigned: the same for every point of the box.
vec2 hf_iv_unassigned() {
    hf_fail();
    return vec2(0.0);
}
