// Interval form of hfA_HSVToRGB (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_hsvtorgb_ivHF_SUFFIX(vec2 hsv[HF_LEN_0], inout vec2 rgb[HF_LEN_1]) {
    return vec2(0.0);
}
