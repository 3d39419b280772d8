// Interval form of hfA_RGBToHSV: 1; the output unknown.
// A coarse sound form; the point form is a_rgb_to_hsv.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_rgbtohsv_ivHF_SUFFIX(vec2 rgb[HF_LEN_0], inout vec2 hsv[HF_LEN_1]) {
    for (int i = 0; i < HF_LEN_1; ++i) {
        hsv[i] = hf_interval_unknown();
    }
    return vec2(1.0);
}
