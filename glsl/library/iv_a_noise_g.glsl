// Interval form of hfA_NoiseG: unknown (a coarse form).
// A coarse sound form; the point form is a_noise_g.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_noiseg_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 freq, vec2 phase) {
    return hf_interval_unknown();
}
