// Interval form of hfSuperell (docs/interval.md): decreasing in each scaled distance for s1 > 0
// (increasing for s1 < 0), so bounded by its values at the two extreme corners; needs
// single-number shape parameters. Twin: iv_superell() in hf2glsl/library/primitives.cpp.
vec2 hf_superell_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 a, vec2 b, vec2 c,
                             vec2 s1, vec2 s2) {
    int sentinel = hf_iv_any_sentinel(
        hf_iv_any_sentinel(hf_iv_any_sentinel(hf_iv_below_eps(a), hf_iv_below_eps(b)),
                           hf_iv_any_sentinel(hf_iv_below_eps(c), hf_iv_below_eps(s1))),
        hf_iv_below_eps(s2));
    if (sentinel != 0) {
        return hf_iv_sentinel_or(sentinel, vec2(0.0));
    }
    if (!hf_iv_is_point(s1) || !hf_iv_is_point(s2)) {
        return hf_iv_no_form();
    }
    vec2 sx = hf_iv_abs(hf_iv_divide(hf_iv_sub(x[0], center[0]), a));
    vec2 sy = hf_iv_abs(hf_iv_divide(hf_iv_sub(x[1], center[1]), b));
    vec2 sz = hf_iv_abs(hf_iv_divide(hf_iv_sub(x[2], center[2]), c));
    float near = hf_superell_value(vec3(sx.x, sy.x, sz.x), s1.x, s2.x);
    float far = hf_superell_value(vec3(sx.y, sy.y, sz.y), s1.x, s2.x);
    if (hf_iv_is_point(sx) && hf_iv_is_point(sy) && hf_iv_is_point(sz)) {
        return hf_iv_exact(near);
    }
    vec2 r = hf_iv_corners(near, far, near, far);
    float e = 1.0 + abs(2.0 / s1.x) + abs(2.0 / s2.x);
    return hf_iv_widen_by(r, 16.0 * e * (1.0 + max(abs(r.x), abs(r.y))));
}
