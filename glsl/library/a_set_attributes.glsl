// hfA_SetAttributes(f, s, s1): s = s1 over the shorter length where f >= 0; 1.
// Twin: eval_set_attributes() in hf2glsl/library/attributes.cpp.
float hf_a_setattributesHF_SUFFIX(float f, inout float s[HF_LEN_1], float s1[HF_LEN_2]) {
    if (f >= 0.0) {
        for (int i = 0; i < min(HF_LEN_1, HF_LEN_2); ++i) {
            s[i] = s1[i];
        }
    }
    return 1.0;
}
