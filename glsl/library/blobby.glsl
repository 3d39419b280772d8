// hfBlobby(x, x0, y0, z0, a, b, T): sum of b[i] exp(-a[i] |p - q[i]|^2) - T; N = length of x0.
float hf_blobbyHF_SUFFIX(float x[HF_LEN_0], float x0[HF_LEN_1], float y0[HF_LEN_2],
                         float z0[HF_LEN_3], float a[HF_LEN_4], float b[HF_LEN_5], float t) {
    vec3 p = hf_point(x);
    float sum = 0.0;
    for (int i = 0; i < HF_LEN_1; ++i) {
        vec3 d = p - vec3(x0[i], y0[i], z0[i]);
        sum += b[i] * exp(-a[i] * dot(d, d));
    }
    return sum - t;
}
