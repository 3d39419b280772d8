// hfEllConeX(x, center, a, b): d1^2 - (d2/a)^2 - (d3/b)^2.
float hf_ellconexHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float a, float b) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_ell_cone_value(d.x, d.y, d.z, a, b);
}
