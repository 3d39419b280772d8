// hfA_SetColor(f, s, r, g, b): s[1..3] = r, g, b where f >= 0 (those of them s has); 1.
// Twin: eval_set_color() in hf2glsl/library/attributes.cpp.
float hf_a_setcolorHF_SUFFIX(float f, inout float s[HF_LEN_1], float r, float g, float b) {
    if (f >= 0.0) {
        float rgb[3] = float[3](r, g, b);
        for (int i = 0; i < min(HF_LEN_1, 3); ++i) {
            s[i] = rgb[i];
        }
    }
    return 1.0;
}
