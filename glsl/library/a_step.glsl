// hfA_Step(f, a).
// Placeholder until attributes are computed: evaluates to 0
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_stepHF_SUFFIX(float f, float a) {
    return 0.0;
}
