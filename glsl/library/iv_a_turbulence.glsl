// Interval form of hfA_Turbulence (docs/interval.md): 0, arrays unchanged, as the point form.
// Twin: iv_attribute_placeholder() in hf2glsl/library/attributes.cpp.
vec2 hf_a_turbulence_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 freq) {
    return vec2(0.0);
}
