// Interval form of hfA_CheckerBoard (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_checkerboard_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 block_size[HF_LEN_1],
                                    vec2 gap_size[HF_LEN_2], inout vec2 attributes[HF_LEN_3],
                                    vec2 input_block[HF_LEN_4], vec2 input_gap[HF_LEN_5]) {
    return vec2(0.0);
}
