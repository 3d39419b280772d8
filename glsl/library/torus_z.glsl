// hfTorusZ(x, center, R, r0): ring of radius R in the plane perpendicular to z, tube radius r0.
float hf_toruszHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float ring, float tube) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_torus_value(d.z, d.x, d.y, ring, tube);
}
