// hfA_Wave(x, borne1, borne2, freq).
// Placeholder until attributes are computed: evaluates to 0
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_waveHF_SUFFIX(float x, float borne1, float borne2, float freq) {
    return 0.0;
}
