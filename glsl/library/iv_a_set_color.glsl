// Interval form of hfA_SetColor (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_setcolor_ivHF_SUFFIX(vec2 f, inout vec2 s[HF_LEN_1], vec2 r, vec2 g, vec2 b) {
    return vec2(0.0);
}
