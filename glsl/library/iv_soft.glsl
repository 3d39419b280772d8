// Interval form of hfSoft (docs/interval.md): each kernel decreases in r^2 on [0, d^2] and is 0
// beyond. Needs single-number radii. Twin: iv_soft() in hf2glsl/library/primitives.cpp.
vec2 hf_soft_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 x0[HF_LEN_1], vec2 y0[HF_LEN_2],
                         vec2 z0[HF_LEN_3], vec2 d[HF_LEN_4], vec2 t) {
    vec2 sum = vec2(0.0);
    for (int i = 0; i < HF_LEN_1; ++i) {
        int positive = hf_iv_positive_radius(d[i]);
        if (positive < 0) {
            return hf_iv_no_form();
        }
        if (positive == 0) {
            continue;
        }
        vec2 r2 = hf_iv_sum_of_squares(hf_iv_sub(x[0], x0[i]), hf_iv_sub(x[1], y0[i]),
                                       hf_iv_sub(x[2], z0[i]));
        vec2 kernel = hf_iv_is_point(r2)
                          ? vec2(hf_soft_term(r2.x, d[i].x))
                          : hf_iv_widen_by(vec2(hf_soft_term(r2.y, d[i].x),
                                                hf_soft_term(max(r2.x, 0.0), d[i].x)),
                                           8.0);
        sum = hf_iv_add(sum, kernel);
    }
    return hf_iv_sub(sum, t);
}
