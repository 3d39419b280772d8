// hfA_Cerp(s, s1, s2, f, fmin, fmax).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_cerpHF_SUFFIX(inout float s[HF_LEN_0], float s1[HF_LEN_1], float s2[HF_LEN_2], float f,
                         float fmin, float fmax) {
    return 0.0;
}
