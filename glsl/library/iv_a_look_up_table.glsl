// Interval form of hfA_LookUpTable: 1; the output unknown.
// A coarse sound form; the point form is a_look_up_table.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_lookuptable_ivHF_SUFFIX(vec2 t, inout vec2 attributes[HF_LEN_1],
                                   vec2 input_attr[HF_LEN_2], vec2 input_map[HF_LEN_3]) {
    for (int i = 0; i < HF_LEN_1; ++i) {
        attributes[i] = hf_interval_unknown();
    }
    return vec2(1.0);
}
