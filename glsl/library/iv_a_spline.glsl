// Interval form of hfA_Spline: 1; s unknown.
// A coarse sound form; the point form is a_spline.glsl (twin of attributes.cpp's interval forms,
// which are exact at single numbers).
vec2 hf_a_spline_ivHF_SUFFIX(inout vec2 s[HF_LEN_0], vec2 knots[HF_LEN_1], vec2 x, vec2 xmin,
                              vec2 xmax) {
    for (int i = 0; i < HF_LEN_0; ++i) {
        s[i] = hf_interval_unknown();
    }
    return vec2(1.0);
}
