// Interval form of hfA_Clamp: unknown (a coarse form; the point form is exact).
// A coarse sound form; the point form is a_clamp.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_clamp_ivHF_SUFFIX(vec2 f, vec2 a, vec2 b) {
    return hf_interval_unknown();
}
