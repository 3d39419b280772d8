// Interval form of hfA_Step: 0 or 1.
// A coarse sound form; the point form is a_step.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_step_ivHF_SUFFIX(vec2 f, vec2 a) {
    return vec2(0.0, 1.0);
}
