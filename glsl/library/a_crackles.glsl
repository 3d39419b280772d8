// hfA_Crackles(x, attributes, freq, input_attr, input_map).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_cracklesHF_SUFFIX(float x[HF_LEN_0], inout float attributes[HF_LEN_1], float freq,
                             inout float input_attr[HF_LEN_3], float input_map[HF_LEN_4]) {
    return 0.0;
}
