// Interval form of hfSawtooth (docs/interval.md): the sum of its terms over the interval t.
// Needs single-number n, a and f. Twin: iv_sawtooth() in hf2glsl/library/distance.cpp.
vec2 hf_sawtooth_ivHF_SUFFIX(vec2 t, vec2 n, vec2 a, vec2 f) {
    if (!hf_iv_is_point(n) || !hf_iv_is_point(a) || !hf_iv_is_point(f)) {
        return hf_iv_no_form();
    }
    const float pi = 3.14159265358979323846;
    float terms = trunc(n.x);
    if (terms <= 1.0) {
        return vec2(0.0);
    }
    if (!(terms <= float(HF_LOOP_CAP)) || a.x == 0.0) {
        hf_fail();
        return vec2(0.0);
    }
    vec2 sum = vec2(0.5);
    for (int i = 1; i < int(terms); ++i) {
        vec2 angle = hf_iv_mul(hf_iv_mul(vec2(2.0 * pi * float(i)), f), t);
        sum = hf_iv_sub(sum, hf_iv_divide(hf_iv_sin(angle), vec2(float(i))));
    }
    return hf_iv_mul(sum, vec2(2.0 / (a.x * pi)));
}
