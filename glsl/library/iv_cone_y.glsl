// Interval form of hfConeY (docs/interval.md). Twin: iv_cone_y() in
// hf2glsl/library/primitives.cpp.
vec2 hf_coney_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 r) {
    return hf_iv_ell_cone_value(hf_iv_sub(x[1], center[1]), hf_iv_sub(x[0], center[0]),
                                hf_iv_sub(x[2], center[2]), r, r);
}
