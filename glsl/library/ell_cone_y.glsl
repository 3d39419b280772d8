// hfEllConeY(x, center, a, b): d2^2 - (d1/a)^2 - (d3/b)^2.
float hf_ellconeyHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float a, float b) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_ell_cone_value(d.y, d.x, d.z, a, b);
}
