// Interval form of hfA_NoiseG (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_noiseg_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 freq, vec2 phase) {
    return vec2(0.0);
}
