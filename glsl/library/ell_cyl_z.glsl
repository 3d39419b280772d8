// hfEllCylZ(x, center, a, b): 1 - (d1/a)^2 - (d2/b)^2; sentinel for a or b ~ 0.
float hf_ellcylzHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float a, float b) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_ell_cyl_value(d.x, d.y, a, b);
}
