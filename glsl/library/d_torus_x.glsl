// hfDTorusX(x, center, R, r0): minus the distance to the torus about the x axis with ring
// radius R and tube radius r0. Twin: eval_d_torus_x() in hf2glsl/library/distance.cpp.
float hf_dtorusxHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float ring, float tube) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_d_torus_value(d.x, d.y, d.z, ring, tube);
}
