// hfDConeZ(x, center, R) with the axis along z: minus the distance to the double cone of
// half-angle atan(R). Twin: eval_d_cone_z() in hf2glsl/library/distance.cpp.
float hf_dconezHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float r) {
    vec3 d = hf_point(x) - hf_point(center);
    return hf_d_cone_value(d.z, d.x, d.y, r);
}
