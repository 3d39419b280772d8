// hfTorusY(x, center, R, r0): ring of radius R in the plane perpendicular to y, tube radius r0.
float hf_torusyHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float ring, float tube) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_torus_value(d.y, d.x, d.z, ring, tube);
}
