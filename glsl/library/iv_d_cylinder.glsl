// Interval form of hfDCylinder (docs/interval.md): a distance, bounded by its value at the box's
// centre plus or minus the half-diagonal. Needs single-number centre, axis and R. Twin:
// iv_d_cylinder() in hf2glsl/library/distance.cpp.
vec2 hf_dcylinder_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 u[HF_LEN_2],
                              vec2 r) {
    vec3 c;
    vec3 axis;
    if (!hf_iv_point3(center[0], center[1], center[2], c) ||
        !hf_iv_point3(u[0], u[1], u[2], axis) || !hf_iv_is_point(r)) {
        return hf_iv_no_form();
    }
    if (dot(axis, axis) == 0.0) {
        hf_fail();
        return vec2(0.0);
    }
    vec3 p = hf_iv_box_centre(x);
    float at_x[HF_LEN_0] = float[HF_LEN_0](p.x, p.y, p.z);
    float at_center[HF_LEN_1] = float[HF_LEN_1](c.x, c.y, c.z);
    float at_u[HF_LEN_2] = float[HF_LEN_2](axis.x, axis.y, axis.z);
    bool was_failed = hf_failed;
    hf_failed = false;
    float centre = hf_dcylinderHF_SUFFIX(at_x, at_center, at_u, r.x);
    bool failed = hf_failed;
    hf_failed = was_failed;
    return hf_iv_lipschitz(centre, failed, hf_iv_box_half_diagonal(x), abs(r.x));
}
