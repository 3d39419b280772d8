// Interval form of hfEllipsoid (docs/interval.md). Twin: iv_ellipsoid() in
// hf2glsl/library/primitives.cpp.
vec2 hf_ellipsoid_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 a, vec2 b, vec2 c) {
    int sentinel = hf_iv_any_sentinel(hf_iv_any_sentinel(hf_iv_below_eps(a), hf_iv_below_eps(b)),
                                      hf_iv_below_eps(c));
    if (sentinel != 0) {
        return hf_iv_sentinel_or(sentinel, vec2(0.0));
    }
    vec2 sx = hf_iv_divide(hf_iv_sub(x[0], center[0]), a);
    vec2 sy = hf_iv_divide(hf_iv_sub(x[1], center[1]), b);
    vec2 sz = hf_iv_divide(hf_iv_sub(x[2], center[2]), c);
    return hf_iv_sub(vec2(1.0), hf_iv_sum_of_squares(sx, sy, sz));
}
