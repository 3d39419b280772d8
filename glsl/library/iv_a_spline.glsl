// Interval form of hfA_Spline (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_spline_ivHF_SUFFIX(inout vec2 s[HF_LEN_0], vec2 knots[HF_LEN_1], vec2 x, vec2 xmin,
                              vec2 xmax) {
    return vec2(0.0);
}
