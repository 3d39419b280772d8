// hfA_CheckerBoard(x, block_size, gap_size, attributes, input_block, input_gap).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_checkerboardHF_SUFFIX(float x[HF_LEN_0], float block_size[HF_LEN_1],
                                 float gap_size[HF_LEN_2], inout float attributes[HF_LEN_3],
                                 float input_block[HF_LEN_4], float input_gap[HF_LEN_5]) {
    return 0.0;
}
