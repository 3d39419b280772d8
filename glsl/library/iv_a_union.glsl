// Interval form of hfA_Union: the value and the output unknown.
// A coarse sound form; the point form is a_union.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_union_ivHF_SUFFIX(vec2 f1, vec2 f2, inout vec2 attributes[HF_LEN_2],
                             vec2 input1[HF_LEN_3], vec2 input2[HF_LEN_4], vec2 op) {
    for (int i = 0; i < HF_LEN_2; ++i) {
        attributes[i] = hf_interval_unknown();
    }
    return hf_interval_unknown();
}
