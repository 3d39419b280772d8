// Interval form of hfConvPoint (docs/interval.md). Twin: iv_conv_point() in
// hf2glsl/library/convolution.cpp.
vec2 hf_convpoint_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 vect[HF_LEN_1], vec2 s[HF_LEN_2], vec2 t) {
    vec2 f = vec2(0.0);
    for (int n = 0; n < HF_LEN_2; ++n) {
        vec2 r2 = hf_iv_add(hf_iv_add(hf_iv_square(hf_iv_sub(vect[3 * n], x[0])),
                                      hf_iv_square(hf_iv_sub(vect[3 * n + 1], x[1]))),
                            hf_iv_square(hf_iv_sub(vect[3 * n + 2], x[2])));
        vec2 k = hf_iv_add(vec2(1.0), hf_iv_mul(hf_iv_square(s[n]), r2));
        f = hf_iv_add(f, hf_iv_divide(vec2(1.0), hf_iv_square(k)));
    }
    return hf_iv_sub(f, t);
}
