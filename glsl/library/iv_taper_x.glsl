// Interval form of hfTaperX (docs/interval.md). Twin: iv_taper_x() in
// hf2glsl/library/transformations.cpp.
vec2 hf_taperx_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 c1, vec2 c2, vec2 s1, vec2 s2) {
    vec2 s = hf_iv_taper_scale(xt[0], c1, c2, s1, s2);
    xt[1] = hf_iv_scaled(xt[1], s);
    xt[2] = hf_iv_scaled(xt[2], s);
    return vec2(1.0);
}
