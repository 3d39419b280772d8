// hfConvLineR(x, begin, end, R): segments begin[n] -> end[n] with S = 1/R for R < 1, else 1; the
// threshold is recomputed per segment (the last one counts) and the sum is accumulated only
// while it is below 1, and clamped at 1. Fails on R = 0 or a zero-length segment. Twin:
// eval_conv_line_r() in hf2glsl/library/convolution.cpp.
float hf_convlinerHF_SUFFIX(float x[HF_LEN_0], float begin_points[HF_LEN_1],
                            float end_points[HF_LEN_2], float r) {
    vec3 p = hf_point(x);
    if (r == 0.0) {
        hf_fail();
        return 0.0;
    }
    float s = r < 1.0 ? 1.0 / r : 1.0;
    float f = 0.0;
    float threshold = 0.0;
    for (int n = 0; n < HF_LEN_2 / 3; ++n) {
        vec3 b = vec3(begin_points[3 * n], begin_points[3 * n + 1], begin_points[3 * n + 2]);
        vec3 e = vec3(end_points[3 * n], end_points[3 * n + 1], end_points[3 * n + 2]);
        float l = length(e - b);
        if (l == 0.0) {
            hf_fail();
            return 0.0;
        }
        float pt2 = 1.0 + s * s * r * r;
        float pt = sqrt(pt2);
        float qt2 = 1.0 + s * s * (r * r + l * l);
        threshold = l / (2.0 * pt2 * qt2) + atan(s * l / pt) / (2.0 * s * pt2 * pt);
        float contribution = hf_conv_segment(p, b, e, s);
        if (f < 1.0) {
            f += contribution;
            if (f > 1.0) {
                f = 1.0;
            }
        }
    }
    return f - threshold;
}
