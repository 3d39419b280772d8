// Interval form of hfA_Cerp (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_cerp_ivHF_SUFFIX(inout vec2 s[HF_LEN_0], vec2 s1[HF_LEN_1], vec2 s2[HF_LEN_2], vec2 f,
                            vec2 fmin, vec2 fmax) {
    return vec2(0.0);
}
