// hfSuperell(x, center, a, b, c, s1, s2): 1 - (u + v)^(s2/s1) - w; sentinel for a parameter ~ 0.
// (u + v)^(s2/s1) is computed as m^(2/s1) (1 + (min/m)^(2/s2))^(s2/s1), m = max(|d1/a|, |d2/b|),
// so that u and v cannot overflow for small s2.
float hf_superellHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float a, float b, float c,
                           float s1, float s2) {
    if (abs(a) < HF_EPS || abs(b) < HF_EPS || abs(c) < HF_EPS || abs(s1) < HF_EPS ||
        abs(s2) < HF_EPS) {
        return HF_SENTINEL;
    }
    return hf_superell_value(abs((hf_point(x) - hf_point(center)) / vec3(a, b, c)), s1, s2);
}
