// hfConvLine(x, begin, end, S, T): the segment kernel summed over the segments
// begin[n] -> end[n], minus T. Fails on a zero-length segment or S = 0. Twin: eval_conv_line() in
// hf2glsl/library/convolution.cpp.
float hf_convlineHF_SUFFIX(float x[HF_LEN_0], float begin_points[HF_LEN_1],
                           float end_points[HF_LEN_2], float s[HF_LEN_3], float t) {
    vec3 p = hf_point(x);
    float f = 0.0;
    for (int n = 0; n < HF_LEN_3; ++n) {
        vec3 b = vec3(begin_points[3 * n], begin_points[3 * n + 1], begin_points[3 * n + 2]);
        vec3 e = vec3(end_points[3 * n], end_points[3 * n + 1], end_points[3 * n + 2]);
        if (length(e - b) == 0.0) {
            hf_fail();
            return 0.0;
        }
        if (s[n] == 0.0) {
            hf_fail();
            return 0.0;
        }
        f += hf_conv_segment(p, b, e, s[n]);
    }
    return f - t;
}
