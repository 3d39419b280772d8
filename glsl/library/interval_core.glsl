// Prelude of hf_model_interval: interval values are vec2(lo, hi) (docs/interval.md). Emitted
// after core.glsl in every generated shader.

float hf_inf() {
    return uintBitsToFloat(0x7f800000u);
}

// The interval that says nothing: true infinities (-inf, +inf).
vec2 hf_interval_unknown() {
    return vec2(-hf_inf(), hf_inf());
}
