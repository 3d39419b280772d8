// Interval form of hfConvMesh (docs/interval.md). Needs single-number vertices, indices and S.
// Twin: iv_conv_mesh() in hf2glsl/library/convolution.cpp.
vec2 hf_convmesh_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 vect[HF_LEN_1], vec2 tri[HF_LEN_2],
                             vec2 s[HF_LEN_3], vec2 t) {
    vec2 f = vec2(0.0);
    for (int n = 0; n < HF_LEN_3; ++n) {
        vec3 corner[3];
        for (int j = 0; j < 3; ++j) {
            vec2 index = tri[3 * n + j];
            if (!hf_iv_is_point(index)) {
                return hf_iv_no_form();
            }
            if (!(index.x >= 1.0 && index.x < float(HF_LEN_1 / 3) + 1.0)) {
                hf_fail();
                return vec2(0.0);
            }
            int v = 3 * (int(index.x) - 1);
            if (!hf_iv_point3(vect[v], vect[v + 1], vect[v + 2], corner[j])) {
                return hf_iv_no_form();
            }
        }
        if (!hf_iv_is_point(s[n])) {
            return hf_iv_no_form();
        }
        if (s[n].x == 0.0) {
            hf_fail();
            return vec2(0.0);
        }
        f = hf_iv_add(f, hf_iv_triangle_kernel(x, corner[0], corner[1], corner[2], s[n].x));
    }
    return hf_iv_sub(f, t);
}
