// Interval form of hfConvTriangle (docs/interval.md). Needs single-number vertices and S. Twin:
// iv_conv_triangle() in hf2glsl/library/convolution.cpp.
vec2 hf_convtriangle_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 vect[HF_LEN_1], vec2 s[HF_LEN_2],
                                 vec2 t) {
    vec2 f = vec2(0.0);
    for (int n = 0; n < HF_LEN_2; ++n) {
        int first = 9 * n;
        vec3 a1;
        vec3 a2;
        vec3 a3;
        if (!hf_iv_point3(vect[first], vect[first + 1], vect[first + 2], a1) ||
            !hf_iv_point3(vect[first + 3], vect[first + 4], vect[first + 5], a2) ||
            !hf_iv_point3(vect[first + 6], vect[first + 7], vect[first + 8], a3) ||
            !hf_iv_is_point(s[n])) {
            return hf_iv_no_form();
        }
        if (s[n].x == 0.0) {
            hf_fail();
            return vec2(0.0);
        }
        f = hf_iv_add(f, hf_iv_triangle_kernel(x, a1, a2, a3, s[n].x));
    }
    return hf_iv_sub(f, t);
}
