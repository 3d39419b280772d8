// Interval form of hfA_Modulo: unknown (a coarse form).
// A coarse sound form; the point form is a_modulo.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_modulo_ivHF_SUFFIX(vec2 a, vec2 b) {
    return hf_interval_unknown();
}
