// hfConvArc(x, center, radius, theta, axis, angle, S, T): arcs of radius[n] about center[n],
// theta[n] degrees long, turned by angle[n] degrees about axis[n]; minus T. As the reference
// does, it grows angle[n] by EPS on every call and clamps theta[n] to 360, then sets it to 180
// after handling the excess over 180 as a second arc turned by a further -180 degrees. An array
// passed as several arguments is one parameter (glsl_library.hpp, SharedArrays). Twin:
// eval_conv_arc() in hf2glsl/library/convolution.cpp.
float hf_convarcHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float radius[HF_LEN_2],
                          inout float theta[HF_LEN_3], float axis[HF_LEN_4],
                          inout float angle[HF_LEN_5], float s[HF_LEN_6], float t) {
    float f = 0.0;
    // Each element is read when the reference reads it (hfConvArc.c), so that a call passing
    // one array as several arguments (theta and angle) sees the writes as the reference does.
    for (int n = 0; n < HF_LEN_6; ++n) {
        vec3 c = vec3(center[3 * n], center[3 * n + 1], center[3 * n + 2]);
        float r = radius[n];
        angle[n] += HF_EPS;
        vec3 k = vec3(axis[3 * n], axis[3 * n + 1], axis[3 * n + 2]) + vec3(HF_EPS);
        float k_length = length(k);
        if (k_length < HF_EPS) {
            k_length = HF_EPS;
        }
        k /= k_length;
        float cos_a = cos(HF_CONV_DEGREE * -angle[n]);
        float sin_a = sin(HF_CONV_DEGREE * -angle[n]);
        if (theta[n] > 360.0) {
            theta[n] = 360.0;
        }
        if (theta[n] > 180.0) {
            float excess = (theta[n] - 180.0) * HF_CONV_DEGREE;
            theta[n] = 180.0;
            vec3 local = hf_conv_rotate_about(k, cos_a, sin_a, hf_point(x) - c);
            vec3 turned = hf_conv_rotate_about(vec3(0.0, 0.0, 1.0), cos(HF_CONV_DEGREE * -180.0),
                                               sin(HF_CONV_DEGREE * -180.0), local);
            f += hf_conv_arc_kernel(turned, r, s[n], excess);
        }
        float th = theta[n] * HF_CONV_DEGREE;
        vec3 local = hf_conv_rotate_about(k, cos_a, sin_a, hf_point(x) - c);
        f += hf_conv_arc_kernel(local, r, s[n], th);
    }
    return f - t;
}
