// Interval form of hfA_SetAttributes: 1; s unknown.
// A coarse sound form; the point form is a_set_attributes.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_setattributes_ivHF_SUFFIX(vec2 f, inout vec2 s[HF_LEN_1], vec2 s1[HF_LEN_2]) {
    for (int i = 0; i < HF_LEN_1; ++i) {
        s[i] = hf_interval_unknown();
    }
    return vec2(1.0);
}
