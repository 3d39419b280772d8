// hfA_CheckerBoard(x, block_size, gap_size, output, input_block, input_gap): cells of size
// block + gap per axis (0 past an array's end); strictly inside a cell's block part output =
// input_block, elsewhere input_gap (over input_block's length, as much as output holds); nothing
// is written when the two inputs' lengths differ; 1.
// Twin: eval_checker_board() in hf2glsl/library/attributes.cpp.
float hf_a_checkerboardHF_SUFFIX(float x[HF_LEN_0], float block_size[HF_LEN_1],
                                 float gap_size[HF_LEN_2], inout float attributes[HF_LEN_3],
                                 float input_block[HF_LEN_4], float input_gap[HF_LEN_5]) {
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
        float xi = i < HF_LEN_0 ? x[i] : 0.0;
        float block = i < HF_LEN_1 ? block_size[i] : 0.0;
        float cell = (i < HF_LEN_2 ? gap_size[i] : 0.0) + block;
        float lmin = cell * floor(xi / cell);
        float lmax = lmin + block;
        inside = inside && xi > lmin && xi < lmax;
    }
    if (HF_LEN_4 == HF_LEN_5) {
        for (int i = 0; i < min(HF_LEN_4, HF_LEN_3); ++i) {
            attributes[i] = inside ? input_block[i] : input_gap[i];
        }
    }
    return 1.0;
}
