// Interval form of hfA_Wave (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_wave_ivHF_SUFFIX(vec2 x, vec2 borne1, vec2 borne2, vec2 freq) {
    return vec2(0.0);
}
