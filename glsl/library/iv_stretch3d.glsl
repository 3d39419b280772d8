// Interval form of hfStretch3D (docs/interval.md). Twin: iv_stretch3d() in
// hf2glsl/library/transformations.cpp.
vec2 hf_stretch3d_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 x0[HF_LEN_1], vec2 sx, vec2 sy,
                              vec2 sz) {
    xt[0] = hf_iv_add(x0[0], hf_iv_divide(hf_iv_sub(xt[0], x0[0]), sx));
    xt[1] = hf_iv_add(x0[1], hf_iv_divide(hf_iv_sub(xt[1], x0[1]), sy));
    xt[2] = hf_iv_add(x0[2], hf_iv_divide(hf_iv_sub(xt[2], x0[2]), sz));
    return vec2(1.0);
}
