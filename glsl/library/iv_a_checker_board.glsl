// Interval form of hfA_CheckerBoard: 1; the output unknown.
// A coarse sound form; the point form is a_checker_board.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_checkerboard_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 block_size[HF_LEN_1],
                                    vec2 gap_size[HF_LEN_2], inout vec2 attributes[HF_LEN_3],
                                    vec2 input_block[HF_LEN_4], vec2 input_gap[HF_LEN_5]) {
    for (int i = 0; i < HF_LEN_3; ++i) {
        attributes[i] = hf_interval_unknown();
    }
    return vec2(1.0);
}
