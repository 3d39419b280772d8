// Interval form of hfConvCurve (docs/interval.md). Needs single-number points and S. Twin:
// iv_conv_curve() in hf2glsl/library/convolution.cpp.
vec2 hf_convcurve_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 vect[HF_LEN_1], vec2 s[HF_LEN_2], vec2 t) {
    vec2 f = vec2(0.0);
    for (int n = 0; n < HF_LEN_2; ++n) {
        vec3 b;
        vec3 e;
        if (!hf_iv_point3(vect[3 * n], vect[3 * n + 1], vect[3 * n + 2], b) ||
            !hf_iv_point3(vect[3 * n + 3], vect[3 * n + 4], vect[3 * n + 5], e) ||
            !hf_iv_is_point(s[n])) {
            return hf_iv_no_form();
        }
        if (length(e - b) == 0.0 || s[n].x == 0.0) {
            hf_fail();
            return vec2(0.0);
        }
        f = hf_iv_add(f, hf_iv_segment_kernel(x, b, e, s[n].x));
    }
    return hf_iv_sub(f, t);
}
