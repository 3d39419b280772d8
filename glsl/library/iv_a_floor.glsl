// Interval form of hfA_Floor: unknown (a coarse form).
// A coarse sound form; the point form is a_floor.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_floor_ivHF_SUFFIX(vec2 a) {
    return hf_interval_unknown();
}
