// hfA_SetColor(f, s, r, g, b).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_setcolorHF_SUFFIX(float f, inout float s[HF_LEN_1], float r, float g, float b) {
    return 0.0;
}
