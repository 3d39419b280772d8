// Interval form of hfA_NoiseP: unknown (a coarse form).
// A coarse sound form; the point form is a_noise_p.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_noisep_ivHF_SUFFIX(vec2 x[HF_LEN_0]) {
    return hf_interval_unknown();
}
