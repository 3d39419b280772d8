// hfSphere(x, center, R): R^2 - |p - c|^2.
float hf_sphereHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float r) {
    vec3 d = hf_point(x) - hf_point(center);
    return r * r - dot(d, d);
}
