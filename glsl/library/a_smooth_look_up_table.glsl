// hfA_SmoothLookUpTable(t, output, input_attr, input_map): input_map holds n ascending keys,
// input_attr n entries of output's length (0 past its end). For key[i] <= t < key[i+1] the output
// is entries i and i+1 mixed linearly; otherwise (t below the first key too, as the reference) the
// last entry; 1.
// Twin: eval_smooth_look_up_table() in hf2glsl/library/attributes.cpp.
float hf_a_smoothlookuptableHF_SUFFIX(float t, inout float attributes[HF_LEN_1],
                                float input_attr[HF_LEN_2], float input_map[HF_LEN_3]) {
    int found = -1;
    float l = 0.0;
    if (!(t < input_map[0])) {
        for (int i = 0; i + 1 < HF_LEN_3 && found < 0; ++i) {
            if (t >= input_map[i] && t < input_map[i + 1]) {
                found = i;
                l = (t - input_map[i]) / (input_map[i + 1] - input_map[i]);
            }
        }
    }
    int i = found >= 0 ? found : HF_LEN_3 - 1;
    for (int j = 0; j < HF_LEN_1; ++j) {
        int k0 = HF_LEN_1 * i + j;
        float e0 = k0 >= 0 && k0 < HF_LEN_2 ? input_attr[k0] : 0.0;
        int k1 = HF_LEN_1 * (i + 1) + j;
        float e1 = k1 >= 0 && k1 < HF_LEN_2 ? input_attr[k1] : 0.0;
        attributes[j] = found >= 0 ? (1.0 - l) * e0 + l * e1 : e0;
    }
    return 1.0;
}
