// Interval form of hfBezierVolume (docs/interval.md): the Bernstein sums over intervals, clipped
// by the box's parabolas. Needs single-number l, m, n and bbox. Twin: iv_bezier_volume() in
// hf2glsl/library/primitives.cpp.
vec2 hf_beziervolume_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 l, vec2 m, vec2 n, vec2 bbox[HF_LEN_4],
                                 vec2 w[HF_LEN_5]) {
    for (int k = 0; k < 6; ++k) {
        if (!hf_iv_is_point(bbox[k])) {
            return hf_iv_no_form();
        }
    }
    if (!hf_iv_is_point(l) || !hf_iv_is_point(m) || !hf_iv_is_point(n)) {
        return hf_iv_no_form();
    }
    float count_l = l.x >= 1.0 ? trunc(l.x) : 0.0;
    float count_m = m.x >= 1.0 ? trunc(m.x) : 0.0;
    float count_n = n.x >= 1.0 ? trunc(n.x) : 0.0;
    if (count_l * count_m * count_n > float(HF_LEN_5)) {
        hf_fail();
        return vec2(0.0);
    }
    int size_l = int(min(count_l, float(HF_LEN_5)));
    int size_m = int(min(count_m, float(HF_LEN_5)));
    int size_n = int(min(count_n, float(HF_LEN_5)));
    vec2 u = hf_iv_divide(hf_iv_sub(x[0], bbox[0]), hf_iv_sub(bbox[3], bbox[0]));
    vec2 v = hf_iv_divide(hf_iv_sub(x[1], bbox[1]), hf_iv_sub(bbox[4], bbox[1]));
    vec2 t = hf_iv_divide(hf_iv_sub(x[2], bbox[2]), hf_iv_sub(bbox[5], bbox[2]));
    vec2 value = vec2(0.0);
    for (int i = 0; i < size_l; ++i) {
        vec2 bu = hf_iv_bernstein(i, size_l - 1, u);
        for (int j = 0; j < size_m; ++j) {
            vec2 bt = hf_iv_bernstein(j, size_m - 1, t);
            int row = (i * size_m + j) * size_n;
            for (int k = 0; k < size_n; ++k) {
                value = hf_iv_add(value, hf_iv_mul(hf_iv_mul(hf_iv_mul(bu, bt),
                                                             hf_iv_bernstein(k, size_n - 1, v)),
                                                   w[row + k]));
            }
        }
    }
    vec2 cx = hf_iv_slab(x[0], bbox[0], bbox[3]);
    vec2 cy = hf_iv_slab(x[1], bbox[1], bbox[4]);
    vec2 cz = hf_iv_slab(x[2], bbox[2], bbox[5]);
    vec2 cube = hf_iv_set_intersection(hf_iv_set_intersection(cx, cy), cz);
    return hf_iv_set_intersection(cube, value);
}
