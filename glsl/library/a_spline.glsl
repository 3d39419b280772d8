// hfA_Spline(s, knots, x, xmin, xmax).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_splineHF_SUFFIX(inout float s[HF_LEN_0], float knots[HF_LEN_1], float x, float xmin,
                           float xmax) {
    return 0.0;
}
