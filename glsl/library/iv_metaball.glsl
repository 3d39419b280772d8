// Interval form of hfMetaball (docs/interval.md): each kernel decreases with the distance (it is
// continuous at d/3 and d). Needs single-number radii. Twin: iv_metaball() in
// hf2glsl/library/primitives.cpp.
vec2 hf_metaball_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 x0[HF_LEN_1], vec2 y0[HF_LEN_2],
                             vec2 z0[HF_LEN_3], vec2 b[HF_LEN_4], vec2 d[HF_LEN_5], vec2 t) {
    vec2 sum = vec2(0.0);
    for (int i = 0; i < HF_LEN_1; ++i) {
        int positive = hf_iv_positive_radius(d[i]);
        if (positive < 0) {
            return hf_iv_no_form();
        }
        if (positive == 0) {
            continue;
        }
        vec2 r = hf_iv_sqrt(hf_iv_sum_of_squares(hf_iv_sub(x[0], x0[i]), hf_iv_sub(x[1], y0[i]),
                                                 hf_iv_sub(x[2], z0[i])));
        vec2 kernel = hf_iv_is_point(r)
                          ? vec2(hf_metaball_term(r.x, 1.0, d[i].x))
                          : hf_iv_widen_by(vec2(hf_metaball_term(r.y, 1.0, d[i].x),
                                                hf_metaball_term(r.x, 1.0, d[i].x)),
                                           8.0);
        sum = hf_iv_add(sum, hf_iv_mul(b[i], kernel));
    }
    return hf_iv_sub(sum, t);
}
