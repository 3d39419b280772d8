// Interval form of hfConvLine (docs/interval.md). Needs single-number segments and S. Twin:
// iv_conv_line() in hf2glsl/library/convolution.cpp.
vec2 hf_convline_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 begin_points[HF_LEN_1],
                             vec2 end_points[HF_LEN_2], vec2 s[HF_LEN_3], vec2 t) {
    vec2 f = vec2(0.0);
    for (int n = 0; n < HF_LEN_3; ++n) {
        vec3 b;
        vec3 e;
        if (!hf_iv_point3(begin_points[3 * n], begin_points[3 * n + 1], begin_points[3 * n + 2], b) ||
            !hf_iv_point3(end_points[3 * n], end_points[3 * n + 1], end_points[3 * n + 2], e) ||
            !hf_iv_is_point(s[n])) {
            return hf_iv_no_form();
        }
        if (length(e - b) == 0.0 || s[n].x == 0.0) {
            hf_fail();
            return vec2(0.0);
        }
        f = hf_iv_add(f, hf_iv_segment_kernel(x, b, e, s[n].x));
    }
    return hf_iv_sub(f, t);
}
