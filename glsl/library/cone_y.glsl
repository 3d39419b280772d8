// hfConeY(x, center, R): d2^2 - (d1/R)^2 - (d3/R)^2.
float hf_coneyHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float r) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_ell_cone_value(d.y, d.x, d.z, r, r);
}
