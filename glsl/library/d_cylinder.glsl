// hfDCylinder(x, center, u, R): R minus the distance to the line through center along u; fails
// when u = 0. Twin: eval_d_cylinder() in hf2glsl/library/distance.cpp.
float hf_dcylinderHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float u[HF_LEN_2],
                            float r) {
    vec3 axis = hf_point(u);
    float u2 = dot(axis, axis);
    if (u2 == 0.0) {
        hf_fail();
        return 0.0;
    }
    vec3 cp = cross(axis, hf_point(center) - hf_point(x));
    return r - sqrt(dot(cp, cp) / u2);
}
