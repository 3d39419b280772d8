// Interval form of hfA_SmoothStep (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_smoothstep_ivHF_SUFFIX(vec2 f, vec2 a, vec2 b) {
    return vec2(0.0);
}
