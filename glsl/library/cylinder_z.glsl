// hfCylinderZ(x, center, R): R^2 - d1^2 - d2^2.
float hf_cylinderzHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float r) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_cylinder_value(d.x, d.y, r);
}
