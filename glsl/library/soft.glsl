// hfSoft(x, x0, y0, z0, d, T): Wyvill's soft objects - T; N = length of x0. An element with
// d = 0 contributes nothing.
float hf_softHF_SUFFIX(float x[HF_LEN_0], float x0[HF_LEN_1], float y0[HF_LEN_2],
                       float z0[HF_LEN_3], float d[HF_LEN_4], float t) {
    vec3 p = hf_point(x);
    float sum = 0.0;
    for (int i = 0; i < HF_LEN_1; ++i) {
        vec3 delta = p - vec3(x0[i], y0[i], z0[i]);
        float r2 = dot(delta, delta);
        if (d[i] > 0.0 && sqrt(r2) <= d[i]) {
            float d2 = d[i] * d[i];
            float q = r2 / d2;
            sum += 1.0 - 22.0 * q / 9.0 + 17.0 * q * q / 9.0 - 4.0 * q * q * q / 9.0;
        }
    }
    return sum - t;
}
