// Interval form of hfA_SmoothStep: unknown (b < a gives values outside [0, 1]).
// A coarse sound form; the point form is a_smooth_step.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_smoothstep_ivHF_SUFFIX(vec2 f, vec2 a, vec2 b) {
    return hf_interval_unknown();
}
