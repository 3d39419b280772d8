// hfConeX(x, center, R): d1^2 - (d2/R)^2 - (d3/R)^2.
float hf_conexHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float r) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_ell_cone_value(d.x, d.y, d.z, r, r);
}
