// hfConvCurve(x, vect, S, T): the segment kernel summed over the polyline through the points of
// vect (segment n runs from point n to point n + 1), minus T. Fails on a zero-length segment or
// S = 0. Twin: eval_conv_curve() in hf2glsl/library/convolution.cpp.
float hf_convcurveHF_SUFFIX(float x[HF_LEN_0], float vect[HF_LEN_1], float s[HF_LEN_2],
                            float t) {
    vec3 p = hf_point(x);
    float f = 0.0;
    for (int n = 0; n < HF_LEN_2; ++n) {
        vec3 b = vec3(vect[3 * n], vect[3 * n + 1], vect[3 * n + 2]);
        vec3 e = vec3(vect[3 * n + 3], vect[3 * n + 4], vect[3 * n + 5]);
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
