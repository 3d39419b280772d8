// Interval form of hfConvLineR (docs/interval.md): its accumulation (add while below 1, clamp
// at 1) is increasing in each contribution, so it runs on both bounds. Needs single-number
// segments and R. Twin: iv_conv_line_r() in hf2glsl/library/convolution.cpp.
vec2 hf_convliner_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 begin_points[HF_LEN_1],
                              vec2 end_points[HF_LEN_2], vec2 radius) {
    if (!hf_iv_is_point(radius)) {
        return hf_iv_no_form();
    }
    float r = radius.x;
    if (r == 0.0) {
        hf_fail();
        return vec2(0.0);
    }
    float s = r < 1.0 ? 1.0 / r : 1.0;
    vec2 f = vec2(0.0);
    float threshold = 0.0;
    for (int n = 0; n < HF_LEN_2 / 3; ++n) {
        vec3 b;
        vec3 e;
        if (!hf_iv_point3(begin_points[3 * n], begin_points[3 * n + 1], begin_points[3 * n + 2], b) ||
            !hf_iv_point3(end_points[3 * n], end_points[3 * n + 1], end_points[3 * n + 2], e)) {
            return hf_iv_no_form();
        }
        float l = length(e - b);
        if (l == 0.0) {
            hf_fail();
            return vec2(0.0);
        }
        float pt2 = 1.0 + s * s * r * r;
        float pt = sqrt(pt2);
        float qt2 = 1.0 + s * s * (r * r + l * l);
        threshold = l / (2.0 * pt2 * qt2) + atan(s * l / pt) / (2.0 * s * pt2 * pt);
        vec2 contribution = hf_iv_segment_kernel(x, b, e, s);
        for (int k = 0; k < 2; ++k) {
            if (f[k] < 1.0) {
                f[k] += contribution[k];
                if (f[k] > 1.0) {
                    f[k] = 1.0;
                }
            }
        }
        f = hf_iv_widen(f);
    }
    // The threshold is hf_model's up to rounding: widened by its own magnitude.
    return hf_iv_sub(f, hf_iv_widen_by(vec2(threshold), 16.0 * abs(threshold)));
}
