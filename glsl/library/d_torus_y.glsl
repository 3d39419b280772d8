// hfDTorusY(x, center, R, r0): minus the distance to the torus about the y axis with ring
// radius R and tube radius r0. Twin: eval_d_torus_y() in hf2glsl/library/distance.cpp.
float hf_dtorusyHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float ring, float tube) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_d_torus_value(d.y, d.x, d.z, ring, tube);
}
