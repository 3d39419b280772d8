// hfMetaball(x, x0, y0, z0, b, d, T): Nishimura's piecewise quadratic field - T; N = length of x0.
float hf_metaballHF_SUFFIX(float x[HF_LEN_0], float x0[HF_LEN_1], float y0[HF_LEN_2],
                           float z0[HF_LEN_3], float b[HF_LEN_4], float d[HF_LEN_5], float t) {
    vec3 p = hf_point(x);
    float sum = 0.0;
    for (int i = 0; i < HF_LEN_1; ++i) {
        if (d[i] > 0.0) {
            float r = length(p - vec3(x0[i], y0[i], z0[i]));
            float rd = r / d[i];
            if (r <= d[i] / 3.0) {
                sum += b[i] * (1.0 - 3.0 * rd * rd);
            } else if (r < d[i]) {
                sum += 1.5 * b[i] * (1.0 - rd) * (1.0 - rd);
            }
        }
    }
    return sum - t;
}
