// hfA_RGBToHSV(rgb, hsv).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_rgbtohsvHF_SUFFIX(float rgb[HF_LEN_0], inout float hsv[HF_LEN_1]) {
    return 0.0;
}
