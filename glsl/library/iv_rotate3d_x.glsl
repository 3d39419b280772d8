// Interval form of hfRotate3DX (docs/interval.md). Twin: iv_rotate3d_x() in
// hf2glsl/library/transformations.cpp.
vec2 hf_rotate3dx_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 theta) {
    mat2 r = hf_iv_rotate_pair(xt[1], xt[2], theta);
    xt[1] = r[0];
    xt[2] = r[1];
    return vec2(1.0);
}
