// hfA_Modulo(a, b).
// Placeholder until attributes are computed: evaluates to 0
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_moduloHF_SUFFIX(float a, float b) {
    return 0.0;
}
