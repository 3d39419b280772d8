// hfA_Union(f1, f2, attributes, input1, input2, op).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_unionHF_SUFFIX(float f1, float f2, inout float attributes[HF_LEN_2],
                          float input1[HF_LEN_3], float input2[HF_LEN_4], float op) {
    return 0.0;
}
