// hfEllipsoid(x, center, a, b, c): 1 - |(p - c) / (a, b, c)|^2; sentinel for a half-axis ~ 0.
float hf_ellipsoidHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float a, float b,
                            float c) {
    if (abs(a) < HF_EPS || abs(b) < HF_EPS || abs(c) < HF_EPS) {
        return HF_SENTINEL;
    }
    vec3 s = (hf_point(x) - hf_point(center)) / vec3(a, b, c);
    return 1.0 - dot(s, s);
}
