// Interval form of hfScale3D (docs/interval.md). Twin: iv_scale3d() in
// hf2glsl/library/transformations.cpp.
vec2 hf_scale3d_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 sx, vec2 sy, vec2 sz) {
    xt[0] = hf_iv_divide(xt[0], sx);
    xt[1] = hf_iv_divide(xt[1], sy);
    xt[2] = hf_iv_divide(xt[2], sz);
    return vec2(1.0);
}
