// Interval form of hfA_Wave: unknown (a coarse form).
// A coarse sound form; the point form is a_wave.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_wave_ivHF_SUFFIX(vec2 x, vec2 borne1, vec2 borne2, vec2 freq) {
    return hf_interval_unknown();
}
