// Interval form of hfA_HSVToRGB: 1; the output unknown.
// A coarse sound form; the point form is a_hsv_to_rgb.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_hsvtorgb_ivHF_SUFFIX(vec2 hsv[HF_LEN_0], inout vec2 rgb[HF_LEN_1]) {
    for (int i = 0; i < HF_LEN_1; ++i) {
        rgb[i] = hf_interval_unknown();
    }
    return vec2(1.0);
}
