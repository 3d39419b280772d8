// Interval form of hfBlobby (docs/interval.md): each element's b exp(-a r^2) over the box's
// interval of r^2. Twin: iv_blobby() in hf2glsl/library/primitives.cpp.
vec2 hf_blobby_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 x0[HF_LEN_1], vec2 y0[HF_LEN_2],
                           vec2 z0[HF_LEN_3], vec2 a[HF_LEN_4], vec2 b[HF_LEN_5], vec2 t) {
    vec2 sum = vec2(0.0);
    for (int i = 0; i < HF_LEN_1; ++i) {
        vec2 r2 = hf_iv_sum_of_squares(hf_iv_sub(x[0], x0[i]), hf_iv_sub(x[1], y0[i]),
                                       hf_iv_sub(x[2], z0[i]));
        sum = hf_iv_add(sum, hf_iv_mul(b[i], hf_iv_exp(hf_iv_mul(hf_iv_neg(a[i]), r2))));
    }
    return hf_iv_sub(sum, t);
}
