// Interval form of hfA_Lerp: t and s unknown.
// A coarse sound form; the point form is a_lerp.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_lerp_ivHF_SUFFIX(inout vec2 s[HF_LEN_0], vec2 s1[HF_LEN_1], vec2 s2[HF_LEN_2], vec2 f,
                            vec2 fmin, vec2 fmax) {
    for (int i = 0; i < HF_LEN_0; ++i) {
        s[i] = hf_interval_unknown();
    }
    return hf_interval_unknown();
}
