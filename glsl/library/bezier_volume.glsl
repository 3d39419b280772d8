// hfBezierVolume(x, l, m, n, bbox, w): trivariate Bezier function clipped to bbox. l, m, n are
// the numbers of control values per axis (truncated toward 0); w must hold l*m*n of them. The
// Bernstein values are computed on the fly, so every loop is bounded by the length of w.
float hf_beziervolumeHF_SUFFIX(float x[HF_LEN_0], float l, float m, float n,
                               float bbox[HF_LEN_4], float w[HF_LEN_5]) {
    float count_l = l >= 1.0 ? trunc(l) : 0.0;
    float count_m = m >= 1.0 ? trunc(m) : 0.0;
    float count_n = n >= 1.0 ? trunc(n) : 0.0;
    if (count_l * count_m * count_n > float(HF_LEN_5)) {
        hf_fail();
        return 0.0;
    }
    int size_l = int(min(count_l, float(HF_LEN_5)));
    int size_m = int(min(count_m, float(HF_LEN_5)));
    int size_n = int(min(count_n, float(HF_LEN_5)));
    vec3 p = hf_point(x);
    float u = hf_divide(p.x - bbox[0], bbox[3] - bbox[0]);
    float v = hf_divide(p.y - bbox[1], bbox[4] - bbox[1]);
    float t = hf_divide(p.z - bbox[2], bbox[5] - bbox[2]);
    float value = 0.0;
    // Control values per axis up to which the bases are kept in arrays (a local: the file is
    // copied once per instance).
    const int k_bezier_point_cached_size = 16;
    if (size_m <= k_bezier_point_cached_size && size_n <= k_bezier_point_cached_size) {
        // The t and v bases computed once each, not once per row: the same products, with a
        // sixth of the loop iterations at 4x4x4 (llvmpipe's loop limit counts them).
        float bt[k_bezier_point_cached_size];
        float bv[k_bezier_point_cached_size];
        for (int j = 0; j < size_m; ++j) {
            bt[j] = hf_bernstein(j, size_m - 1, t);
        }
        for (int k = 0; k < size_n; ++k) {
            bv[k] = hf_bernstein(k, size_n - 1, v);
        }
        for (int i = 0; i < size_l; ++i) {
            float bu = hf_bernstein(i, size_l - 1, u);
            for (int j = 0; j < size_m; ++j) {
                int row = (i * size_m + j) * size_n;
                for (int k = 0; k < size_n; ++k) {
                    value += bu * bt[j] * bv[k] * w[row + k];
                }
            }
        }
    } else {
        for (int i = 0; i < size_l; ++i) {
            float bu = hf_bernstein(i, size_l - 1, u);
            for (int j = 0; j < size_m; ++j) {
                float bt = hf_bernstein(j, size_m - 1, t);
                int row = (i * size_m + j) * size_n;
                for (int k = 0; k < size_n; ++k) {
                    value += bu * bt * hf_bernstein(k, size_n - 1, v) * w[row + k];
                }
            }
        }
    }
    float cx = (bbox[3] - p.x) * (p.x - bbox[0]);
    float cy = (bbox[4] - p.y) * (p.y - bbox[1]);
    float cz = (bbox[5] - p.z) * (p.z - bbox[2]);
    float cube = hf_set_intersection(hf_set_intersection(cx, cy), cz);
    return hf_set_intersection(cube, value);
}
