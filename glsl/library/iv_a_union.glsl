// Interval form of hfA_Union (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_union_ivHF_SUFFIX(vec2 f1, vec2 f2, inout vec2 attributes[HF_LEN_2],
                             vec2 input1[HF_LEN_3], vec2 input2[HF_LEN_4], vec2 op) {
    return vec2(0.0);
}
