// hfA_HSVToRGB(hsv, rgb).
// Placeholder until attributes are computed: evaluates to 0 and leaves its arrays unchanged
// (docs/semantics-attributes.md). Twin: eval_attribute_placeholder() in
// hf2glsl/library/attributes.cpp.
float hf_a_hsvtorgbHF_SUFFIX(float hsv[HF_LEN_0], inout float rgb[HF_LEN_1]) {
    return 0.0;
}
