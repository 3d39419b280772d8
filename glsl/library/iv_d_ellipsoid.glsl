// Interval form of hfDEllipsoid (docs/interval.md): a distance, bounded by its value at the box's
// centre plus or minus the half-diagonal; unknown for a half-axis below 1. Needs single-number
// centre and axes. Twin:
// iv_d_ellipsoid() in hf2glsl/library/distance.cpp.
vec2 hf_dellipsoid_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 a, vec2 b, vec2 c) {
    vec3 q;
    if (!hf_iv_point3(center[0], center[1], center[2], q) || !hf_iv_is_point(a) ||
        !hf_iv_is_point(b) || !hf_iv_is_point(c)) {
        return hf_iv_no_form();
    }
    vec3 p = hf_iv_box_centre(x);
    float at_x[HF_LEN_0] = float[HF_LEN_0](p.x, p.y, p.z);
    float at_center[HF_LEN_1] = float[HF_LEN_1](q.x, q.y, q.z);
    bool was_failed = hf_failed;
    hf_failed = false;
    float centre = hf_dellipsoidHF_SUFFIX(at_x, at_center, a.x, b.x, c.x);
    bool failed = hf_failed;
    hf_failed = was_failed;
    float h = hf_iv_box_half_diagonal(x);
    // Below a half-axis of 1 the point form's iteration can stop far from the closest point, and
    // its value is no distance (iv_d_ellipsoid() says why).
    if (min(min(abs(a.x), abs(b.x)), abs(c.x)) < 1.0 && h != 0.0) {
        return hf_interval_unknown();
    }
    float axes = max(max(abs(a.x), abs(b.x)), abs(c.x));
    return hf_iv_lipschitz(centre, failed, h, axes);
}
