// Interval form of hfDTorusY (docs/interval.md). Twin: iv_d_torus_y() in
// hf2glsl/library/distance.cpp.
vec2 hf_dtorusy_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 r1, vec2 r2) {
    return hf_iv_d_torus_value(hf_iv_sub(x[1], center[1]), hf_iv_sub(x[0], center[0]),
                               hf_iv_sub(x[2], center[2]), r1, r2);
}
