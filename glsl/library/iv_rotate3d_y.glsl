// Interval form of hfRotate3DY (docs/interval.md). Twin: iv_rotate3d_y() in
// hf2glsl/library/transformations.cpp.
vec2 hf_rotate3dy_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 theta) {
    mat2 r = hf_iv_rotate_pair(xt[2], xt[0], theta);
    xt[2] = r[0];
    xt[0] = r[1];
    return vec2(1.0);
}
