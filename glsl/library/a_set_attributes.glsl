// hfA_SetAttributes(f, s, s1).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_setattributesHF_SUFFIX(float f, inout float s[HF_LEN_1], float s1[HF_LEN_2]) {
    return 0.0;
}
