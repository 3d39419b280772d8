// The value of hfSuperell from the scaled distances s = |d / (a, b, c)|: 1 - m^(2/s1)
// (1 + (min/m)^(2/s2))^(s2/s1) - s.z^(2/s1), m = max(s.x, s.y) (the point form and the interval
// form's corners). Twin: superell_value() in hf2glsl/library/primitives.cpp.

// pow(v, e) for v >= 0 as C's: +inf for 0 to a negative power, which GLSL leaves undefined (Mesa
// gives a finite value).
float hf_superell_pow(float v, float e) {
    return v == 0.0 && e < 0.0 ? uintBitsToFloat(0x7f800000u) : pow(v, e);
}

// m^(2/s1) (1 + r^(2/s2))^(s2/s1), r = min/m, as one exp2 of the sum of the logarithms, with
// log2(1 + 2^l) = max(l, 0) + log2(1 + 2^-|l|), l = log2(r^(2/s2)): r^(2/s2) and m^(2/s1) alone
// overflow a float for small s2 and s1 where their product does not. Each power is still infinite
// or 0 where the reference's double one is (beyond 2^1024, below 2^-1075), and inf * 0 is NaN.
float hf_superell_xy(float m, float r, float s1, float s2) {
    float inf = uintBitsToFloat(0x7f800000u);
    float l = r == 0.0 ? (s2 < 0.0 ? inf : -inf) : 2.0 / s2 * log2(r);
    float e1 = 2.0 / s1 * log2(m);
    float e2 = s2 / s1 * (l >= 1024.0 ? inf : max(l, 0.0) + log2(1.0 + exp2(-abs(l))));
    bool infinite = e1 >= 1024.0 || e2 >= 1024.0;
    bool zero = e1 < -1075.0 || e2 < -1075.0;
    if (infinite || zero) {
        return infinite && zero ? uintBitsToFloat(0x7fc00000u) : (infinite ? inf : 0.0);
    }
    return exp2(e1 + e2);
}

float hf_superell_value(vec3 s, float s1, float s2) {
    float big = max(s.x, s.y);
    float xy = big == 0.0 ? 0.0 : hf_superell_xy(big, min(s.x, s.y) / big, s1, s2);
    float w = hf_superell_pow(s.z, 2.0 / s1);
    return 1.0 - xy - w;
}
