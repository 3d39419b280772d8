// hfCylinderX(x, center, R): R^2 - d2^2 - d3^2.
float hf_cylinderxHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float r) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_cylinder_value(d.y, d.z, r);
}
