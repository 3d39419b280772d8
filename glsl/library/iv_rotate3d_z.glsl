// Interval form of hfRotate3DZ (docs/interval.md). Twin: iv_rotate3d_z() in
// hf2glsl/library/transformations.cpp.
vec2 hf_rotate3dz_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 theta) {
    mat2 r = hf_iv_rotate_pair(xt[0], xt[1], theta);
    xt[0] = r[0];
    xt[1] = r[1];
    return vec2(1.0);
}
