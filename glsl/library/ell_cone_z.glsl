// hfEllConeZ(x, center, a, b): d3^2 - (d1/a)^2 - (d2/b)^2.
float hf_ellconezHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float a, float b) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_ell_cone_value(d.z, d.x, d.y, a, b);
}
