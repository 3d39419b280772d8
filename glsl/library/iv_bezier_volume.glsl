// Interval form of hfBezierVolume (docs/interval.md): the Bernstein sums over intervals, clipped
// by the box's parabolas; with at most k_bezier_cached_size control values per axis the sums are
// nested over bases computed once and met with the mean-value form. Needs single-number l, m, n
// and bbox. Twin: iv_bezier_volume() and iv_bezier_sums() in hf2glsl/library/primitives.cpp.
// requires: iv_bernstein_bases.glsl

// sum_i bu_i sum_j bt_j sum_k bv_k c_ijk over the given counts, c the weights (axis < 0) or the
// differences of neighbouring weights along axis 0 (i), 1 (j) or 2 (k).
vec2 hf_iv_nested_sumHF_SUFFIX(vec2 bu[k_bezier_cached_size], vec2 bt[k_bezier_cached_size],
                               vec2 bv[k_bezier_cached_size], vec2 w[HF_LEN_5], ivec3 sizes,
                               int axis) {
    ivec3 step = ivec3(axis == 0 ? 1 : 0, axis == 1 ? 1 : 0, axis == 2 ? 1 : 0);
    ivec3 counts = sizes - step;
    vec2 sum = vec2(0.0);
    for (int i = 0; i < counts.x; ++i) {
        vec2 over_j = vec2(0.0);
        for (int j = 0; j < counts.y; ++j) {
            vec2 over_k = vec2(0.0);
            for (int k = 0; k < counts.z; ++k) {
                vec2 c = w[(i * sizes.y + j) * sizes.z + k];
                if (axis >= 0) {
                    c = hf_iv_sub(w[((i + step.x) * sizes.y + j + step.y) * sizes.z + k + step.z],
                                  c);
                }
                over_k = hf_iv_add(over_k, hf_iv_mul(bv[k], c));
            }
            over_j = hf_iv_add(over_j, hf_iv_mul(bt[j], over_k));
        }
        sum = hf_iv_add(sum, hf_iv_mul(bu[i], over_j));
    }
    return sum;
}

// The nested sums over the box of parameters u (i), t (j), v (k) met with the mean-value form
// (iv_bezier_sums in primitives.cpp).
vec2 hf_iv_bezier_sumsHF_SUFFIX(ivec3 sizes, vec2 u, vec2 t, vec2 v, vec2 w[HF_LEN_5]) {
    vec2 bu[k_bezier_cached_size];
    vec2 bt[k_bezier_cached_size];
    vec2 bv[k_bezier_cached_size];
    hf_iv_bernstein_bases(sizes.x, u, bu);
    hf_iv_bernstein_bases(sizes.y, t, bt);
    hf_iv_bernstein_bases(sizes.z, v, bv);
    vec2 value = hf_iv_nested_sumHF_SUFFIX(bu, bt, bv, w, sizes, -1);
    if (u.x == u.y && t.x == t.y && v.x == v.y) {
        return value;
    }
    vec2 cu[k_bezier_cached_size];
    vec2 ct[k_bezier_cached_size];
    vec2 cv[k_bezier_cached_size];
    hf_iv_bernstein_bases(sizes.x, vec2(0.5 * (u.x + u.y)), cu);
    hf_iv_bernstein_bases(sizes.y, vec2(0.5 * (t.x + t.y)), ct);
    hf_iv_bernstein_bases(sizes.z, vec2(0.5 * (v.x + v.y)), cv);
    vec2 mean = hf_iv_nested_sumHF_SUFFIX(cu, ct, cv, w, sizes, -1);
    // Each derivative's sum times its degree and the half-width of its parameter; the bases of
    // one degree less along that axis go where the others were.
    vec2 lower[k_bezier_cached_size];
    vec2 parameters[3] = vec2[3](u, t, v);
    for (int axis = 0; axis < 3; ++axis) {
        if (sizes[axis] > 1) {
            hf_iv_bernstein_bases(sizes[axis] - 1, parameters[axis], lower);
            vec2 derivative =
                axis == 0   ? hf_iv_nested_sumHF_SUFFIX(lower, bt, bv, w, sizes, 0)
                : axis == 1 ? hf_iv_nested_sumHF_SUFFIX(bu, lower, bv, w, sizes, 1)
                            : hf_iv_nested_sumHF_SUFFIX(bu, bt, lower, w, sizes, 2);
            float half_width = 0.5 * (parameters[axis].y - parameters[axis].x);
            mean = hf_iv_add(mean, hf_iv_mul(hf_iv_mul(vec2(float(sizes[axis] - 1)), derivative),
                                             vec2(-half_width, half_width)));
        }
    }
    vec2 both = vec2(max(value.x, mean.x), min(value.y, mean.y));
    bool finite = !isinf(mean.x) && !isinf(mean.y) && !isnan(mean.x) && !isnan(mean.y);
    return finite && both.x <= both.y ? both : value;
}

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
    if (size_l <= k_bezier_cached_size && size_m <= k_bezier_cached_size &&
        size_n <= k_bezier_cached_size) {
        value = hf_iv_bezier_sumsHF_SUFFIX(ivec3(size_l, size_m, size_n), u, t, v, w);
    } else {
        for (int i = 0; i < size_l; ++i) {
            vec2 bu = hf_iv_bernstein(i, size_l - 1, u);
            for (int j = 0; j < size_m; ++j) {
                vec2 bt = hf_iv_bernstein(j, size_m - 1, t);
                int row = (i * size_m + j) * size_n;
                for (int k = 0; k < size_n; ++k) {
                    value = hf_iv_add(value,
                                      hf_iv_mul(hf_iv_mul(hf_iv_mul(bu, bt),
                                                          hf_iv_bernstein(k, size_n - 1, v)),
                                                w[row + k]));
                }
            }
        }
    }
    vec2 cx = hf_iv_slab(x[0], bbox[0], bbox[3]);
    vec2 cy = hf_iv_slab(x[1], bbox[1], bbox[4]);
    vec2 cz = hf_iv_slab(x[2], bbox[2], bbox[5]);
    vec2 cube = hf_iv_set_intersection(hf_iv_set_intersection(cx, cy), cz);
    return hf_iv_set_intersection(cube, value);
}
