// Interval form of hfA_Floor (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_floor_ivHF_SUFFIX(vec2 a) {
    return vec2(0.0);
}
