// Interval form of hfDEllipsoid (docs/interval.md): the bounds from where the box is (inside:
// [0, min axis]; outside: [-|d|, -(|d| - max axis)]), and for half-axes of at least 1 also the
// centre's value plus or minus the half-diagonal (a distance there). Needs single-number centre
// and axes. Twin: iv_d_ellipsoid() and ellipsoid_reach_bound() in hf2glsl/library/distance.cpp,
// which say why the bounds hold.
vec2 hf_iv_d_ellipsoid_reach(vec2 dx, vec2 dy, vec2 dz, float a, float b, float c) {
    vec2 ratio = hf_iv_add(hf_iv_add(hf_iv_mul(hf_iv_square(dx), hf_iv_exact(1.0 / (a * a))),
                                     hf_iv_mul(hf_iv_square(dy), hf_iv_exact(1.0 / (b * b)))),
                           hf_iv_mul(hf_iv_square(dz), hf_iv_exact(1.0 / (c * c))));
    vec2 reach = hf_iv_sqrt(
        hf_iv_add(hf_iv_add(hf_iv_square(dx), hf_iv_square(dy)), hf_iv_square(dz)));
    float largest = max(max(a, b), c);
    float smallest = min(min(a, b), c);
    // The iterates may step past the root by rounding: a margin of 2^-10 |d|.
    float margin = reach.y / 1024.0 + 1e-6;
    vec2 outside = vec2(-reach.y, min(0.0, largest - reach.x + margin));
    vec2 inside = vec2(0.0, smallest);
    if (ratio.x >= 1.0) {
        return hf_iv_widen(outside);
    }
    if (ratio.y < 1.0) {
        return hf_iv_widen(inside);
    }
    return hf_iv_widen(hf_iv_hull(outside, inside));
}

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
    vec3 axes = abs(vec3(a.x, b.x, c.x));
    float smallest = min(min(axes.x, axes.y), axes.z);
    float largest = max(max(axes.x, axes.y), axes.z);
    if (h == 0.0 || smallest < HF_EPS) {
        return smallest >= 1.0 || h == 0.0 ? hf_iv_lipschitz(centre, failed, h, largest)
                                           : hf_interval_unknown();
    }
    vec2 reach = hf_iv_d_ellipsoid_reach(hf_iv_sub(x[0], hf_iv_exact(q.x)),
                                         hf_iv_sub(x[1], hf_iv_exact(q.y)),
                                         hf_iv_sub(x[2], hf_iv_exact(q.z)), axes.x, axes.y, axes.z);
    if (smallest < 1.0) {
        return reach;
    }
    vec2 lipschitz = hf_iv_lipschitz(centre, failed, h, largest);
    vec2 both = vec2(max(lipschitz.x, reach.x), min(lipschitz.y, reach.y));
    return both.x <= both.y ? both : reach;
}
