// Interval form of hfShift3D (docs/interval.md). Twin: iv_shift3d() in
// hf2glsl/library/transformations.cpp.
vec2 hf_shift3d_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 dx, vec2 dy, vec2 dz) {
    xt[0] = hf_iv_sub(xt[0], dx);
    xt[1] = hf_iv_sub(xt[1], dy);
    xt[2] = hf_iv_sub(xt[2], dz);
    return vec2(1.0);
}
