// hfA_NoiseG(x, freq, phase).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_noisegHF_SUFFIX(float x[HF_LEN_0], float freq, float phase) {
    return 0.0;
}
