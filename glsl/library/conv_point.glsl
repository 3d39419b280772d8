// hfConvPoint(x, vect, S, T): sum over the points q[n] of vect of 1/(1 + S[n]^2 |p - q[n]|^2)^2,
// minus T. Twin: eval_conv_point() in hf2glsl/library/convolution.cpp.
float hf_convpointHF_SUFFIX(float x[HF_LEN_0], float vect[HF_LEN_1], float s[HF_LEN_2],
                            float t) {
    vec3 p = hf_point(x);
    float f = 0.0;
    for (int n = 0; n < HF_LEN_2; ++n) {
        vec3 d = vec3(vect[3 * n], vect[3 * n + 1], vect[3 * n + 2]) - p;
        float k = 1.0 + s[n] * s[n] * dot(d, d);
        f += 1.0 / (k * k);
    }
    return f - t;
}
