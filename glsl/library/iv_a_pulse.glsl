// Interval form of hfA_Pulse: 0 or 1.
// A coarse sound form; the point form is a_pulse.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_pulse_ivHF_SUFFIX(vec2 f, vec2 a, vec2 b) {
    return vec2(0.0, 1.0);
}
