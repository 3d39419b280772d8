// Interval form of hfA_SmoothLookUpTable (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_smoothlookuptable_ivHF_SUFFIX(vec2 t, inout vec2 attributes[HF_LEN_1],
                                         vec2 input_attr[HF_LEN_2], vec2 input_map[HF_LEN_3]) {
    return vec2(0.0);
}
