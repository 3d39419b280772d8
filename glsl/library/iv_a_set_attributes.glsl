// Interval form of hfA_SetAttributes (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_setattributes_ivHF_SUFFIX(vec2 f, inout vec2 s[HF_LEN_1], vec2 s1[HF_LEN_2]) {
    return vec2(0.0);
}
