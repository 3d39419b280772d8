// requires: math.glsl
// Interval forms of LIBRARY.md section 1 (docs/interval.md). Twin: the iv_* functions of
// hf2glsl/library/math.cpp. Monotone functions take their bounds' values, widened by GLSL's
// precision of the built-in (exp 3 + 2|x| ulps, log 2^-21 absolute near 1, the others inherited
// from them); a single number gives exactly hf_model's value. The domain errors exclude the
// points they fail at, and fail for the whole box when no point is left.

// An increasing built-in's values `at` the bounds of `a`, widened by m.
vec2 hf_iv_increasing(vec2 a, vec2 at, float m) {
    if (hf_iv_is_point(a)) {
        return hf_iv_exact(at.x);
    }
    return hf_iv_widen_by(hf_iv_corners(at.x, at.y, at.x, at.y), m);
}

// The largest magnitude of the bounds of `a`.
float hf_iv_magnitude(vec2 a) {
    return max(abs(a.x), abs(a.y));
}

vec2 hf_sqrt_iv(vec2 v) {
    return hf_iv_sqrt(v);
}

vec2 hf_exp_iv(vec2 v) {
    return hf_iv_exp(v);
}

// An increasing logarithm over the positive part of v.
vec2 hf_iv_positive_log(vec2 v, vec2 at) {
    if (!(v.y > 0.0)) {
        hf_fail();
        return vec2(0.0);
    }
    vec2 r = hf_iv_increasing(v, at, 8.0 * (1.0 + hf_iv_magnitude(at)));
    return vec2(v.x > 0.0 ? r.x : -HF_FLT_MAX, r.y);
}

vec2 hf_log_iv(vec2 v) {
    vec2 p = max(v, vec2(1e-38));
    return hf_iv_positive_log(v, vec2(log(p.x), log(p.y)));
}

vec2 hf_logd_iv(vec2 v) {
    vec2 p = max(v, vec2(1e-38));
    return hf_iv_positive_log(v, vec2(log2(p.x), log2(p.y)) * 0.30102999566398120);
}

vec2 hf_sin_iv(vec2 v) {
    return hf_iv_sin(v);
}

vec2 hf_cos_iv(vec2 v) {
    return hf_iv_cos(v);
}

// Increasing on each branch between two poles; unknown across a pole.
vec2 hf_tan_iv(vec2 v) {
    if (hf_iv_is_point(v)) {
        return hf_iv_exact(hf_tan(v.x));
    }
    float pi = 3.14159265358979324;
    if (floor((v.x + 0.5 * pi) / pi) != floor((v.y + 0.5 * pi) / pi)) {
        return hf_interval_unknown();
    }
    vec2 at = vec2(tan(v.x), tan(v.y));
    return hf_iv_increasing(v, at, 16.0 * (1.0 + hf_iv_magnitude(at)) * (1.0 + hf_iv_magnitude(at)));
}

// v clipped to [-1, 1]; fails when nothing is left.
vec2 hf_iv_unit_domain(vec2 v) {
    if (v.x > 1.0 || v.y < -1.0) {
        hf_fail();
        return vec2(0.0);
    }
    return clamp(v, vec2(-1.0), vec2(1.0));
}

vec2 hf_asin_iv(vec2 v) {
    vec2 u = hf_iv_unit_domain(v);
    return hf_iv_increasing(u, vec2(asin(u.x), asin(u.y)), 64.0);
}

vec2 hf_acos_iv(vec2 v) {
    vec2 u = hf_iv_unit_domain(v);
    return hf_iv_increasing(u, vec2(acos(u.y), acos(u.x)), 64.0);
}

vec2 hf_atan_iv(vec2 v) {
    return hf_iv_increasing(v, vec2(atan(v.x), atan(v.y)), 64.0);
}

vec2 hf_abs_iv(vec2 v) {
    return hf_iv_abs(v);
}

vec2 hf_sinh_iv(vec2 v) {
    vec2 at = vec2(sinh(v.x), sinh(v.y));
    return hf_iv_increasing(v, at, (1.0 + hf_iv_magnitude(at)) * (4.0 + hf_iv_magnitude(v)));
}

// Even, increasing in |v|.
vec2 hf_cosh_iv(vec2 v) {
    if (hf_iv_is_point(v)) {
        return hf_iv_exact(cosh(v.x));
    }
    vec2 u = hf_iv_abs(v);
    vec2 at = vec2(cosh(u.x), cosh(u.y));
    return hf_iv_increasing(u, at, (1.0 + hf_iv_magnitude(at)) * (4.0 + hf_iv_magnitude(v)));
}

vec2 hf_tanh_iv(vec2 v) {
    return hf_iv_increasing(v, vec2(hf_tanh(v.x), hf_tanh(v.y)), 16.0);
}

vec2 hf_sign_iv(vec2 v) {
    return vec2(hf_sign(v.x), hf_sign(v.y));
}

// fmod of the rounded arguments: exact for single numbers; otherwise it has the sign of ra,
// |fmod| <= |ra| and |fmod| <= |rb| - 1.
vec2 hf_mod_iv(vec2 a, vec2 b) {
    vec2 ra = hf_iv_round_half_up(a);
    vec2 rb = hf_iv_round_half_up(b);
    if (rb.x == 0.0 && rb.y == 0.0) {
        hf_fail();
        return vec2(0.0);
    }
    if (hf_iv_is_point(ra) && hf_iv_is_point(rb)) {
        return hf_iv_exact(hf_mod(a.x, b.x));
    }
    float limit = hf_iv_magnitude(rb) - 1.0;
    return vec2(ra.x >= 0.0 ? 0.0 : max(ra.x, -limit), ra.y <= 0.0 ? 0.0 : min(ra.y, limit));
}

vec2 hf_max_iv(vec2 a, vec2 b) {
    return hf_iv_max(a, b);
}

vec2 hf_min_iv(vec2 a, vec2 b) {
    return hf_iv_min(a, b);
}

// The angle of a rectangle that holds neither the origin nor a point of the cut (x < 0, y = 0)
// lies between its corners' angles; otherwise [-pi, pi].
vec2 hf_atan2_iv(vec2 y, vec2 x) {
    if (hf_iv_is_point(y) && hf_iv_is_point(x)) {
        return hf_iv_exact(hf_atan2(y.x, x.x));
    }
    float pi = 3.14159265358979324;
    vec2 full = vec2(-pi - 1e-5, pi + 1e-5);
    if (y.x <= 0.0 && y.y >= 0.0 && x.x <= 0.0) {
        return full;
    }
    vec2 r = hf_iv_corners(hf_atan2(y.x, x.x), hf_atan2(y.x, x.y), hf_atan2(y.y, x.x),
                           hf_atan2(y.y, x.y));
    r = hf_iv_widen_by(r, 64.0);
    return vec2(max(r.x, full.x), min(r.y, full.y));
}

vec2 hf_ceil_iv(vec2 v) {
    return vec2(ceil(v.x), ceil(v.y));
}

vec2 hf_floor_iv(vec2 v) {
    return vec2(floor(v.x), floor(v.y));
}

vec2 hf_int_iv(vec2 v) {
    return vec2(trunc(v.x), trunc(v.y));
}

// v - int(v): monotone where int(v) is the same over the interval, else within (-1, 1) with
// the sign of v.
vec2 hf_frac_iv(vec2 v) {
    if (trunc(v.x) == trunc(v.y)) {
        return hf_iv_sub(v, vec2(trunc(v.x)));
    }
    return vec2(v.x >= 0.0 ? 0.0 : -1.0, v.y <= 0.0 ? 0.0 : 1.0);
}
