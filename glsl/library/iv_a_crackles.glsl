// Interval form of hfA_Crackles: 1; the attributes and input_attr (written one past the
// attributes) unknown.
// A coarse sound form; the point form is a_crackles.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_crackles_ivHF_SUFFIX(vec2 x[HF_LEN_0], inout vec2 attributes[HF_LEN_1], vec2 freq,
                                inout vec2 input_attr[HF_LEN_3], vec2 input_map[HF_LEN_4]) {
    for (int i = 0; i < HF_LEN_1; ++i) {
        attributes[i] = hf_interval_unknown();
    }
    for (int i = 0; i < HF_LEN_3; ++i) {
        input_attr[i] = hf_interval_unknown();
    }
    return vec2(1.0);
}
