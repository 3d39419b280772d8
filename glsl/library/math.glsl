// LIBRARY.md section 1: the built-in functions. Twin: hf2glsl/library/math.cpp.

float hf_sqrt(float v) {
    if (v < 0.0) {
        hf_fail();
        return 0.0;
    }
    return sqrt(v);
}

float hf_exp(float v) {
    return exp(v);
}

float hf_log(float v) {
    if (!(v > 0.0)) {
        hf_fail();
        return 0.0;
    }
    return log(v);
}

float hf_logd(float v) {
    if (!(v > 0.0)) {
        hf_fail();
        return 0.0;
    }
    return log2(v) * 0.30102999566398120;
}

float hf_sin(float v) {
    return sin(v);
}

float hf_cos(float v) {
    return cos(v);
}

float hf_tan(float v) {
    if (abs(cos(v)) < HF_EPS) {
        hf_fail();
        return 0.0;
    }
    return tan(v);
}

float hf_asin(float v) {
    if (abs(v) > 1.0) {
        hf_fail();
        return 0.0;
    }
    // From atan, not asin: Mesa's asin and acos are off by up to 3e-4 (GLSL allows it), its
    // atan keeps float precision; (1 - v)(1 + v) keeps it near |v| = 1, where 1 - v*v loses it.
    return atan(v, sqrt((1.0 - v) * (1.0 + v)));
}

float hf_acos(float v) {
    if (abs(v) > 1.0) {
        hf_fail();
        return 0.0;
    }
    return atan(sqrt((1.0 - v) * (1.0 + v)), v); // as hf_asin
}

float hf_atan(float v) {
    return atan(v);
}

float hf_abs(float v) {
    return abs(v);
}

float hf_sinh(float v) {
    return sinh(v);
}

float hf_cosh(float v) {
    return cosh(v);
}

// tanh through exp(-2|v|), which cannot overflow (the built-in may give NaN for large |v|).
float hf_tanh(float v) {
    float e = exp(-2.0 * abs(v));
    return sign(v) * (1.0 - e) / (1.0 + e);
}

float hf_sign(float v) {
    return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

// C fmod (the sign follows a) of both arguments rounded half up.
float hf_mod(float a, float b) {
    float ra = hf_round_half_up(a);
    float rb = hf_round_half_up(b);
    if (rb == 0.0) {
        hf_fail();
        return 0.0;
    }
    return ra - rb * trunc(ra / rb);
}

float hf_max(float a, float b) {
    return a > b ? a : b;
}

float hf_min(float a, float b) {
    return a < b ? a : b;
}

float hf_atan2(float y, float x) {
    if (x == 0.0 && y == 0.0) {
        return 0.0;
    }
    return atan(y, x);
}

float hf_ceil(float v) {
    return ceil(v);
}

float hf_floor(float v) {
    return floor(v);
}

float hf_int(float v) {
    return trunc(v);
}

float hf_frac(float v) {
    return v - trunc(v);
}
