// hfDConeY(x, center, R) with the axis along y: minus the distance to the double cone of
// half-angle atan(R). Twin: eval_d_cone_y() in hf2glsl/library/distance.cpp.
float hf_dconeyHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float r) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_d_cone_value(d.y, d.x, d.z, r);
}
