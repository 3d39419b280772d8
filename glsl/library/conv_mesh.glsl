// hfConvMesh(x, vect, tri, S, T): the triangle kernel summed over the triangles whose 1-based
// vertex numbers (truncated toward 0) are in tri; vertex k is triple k - 1 of vect. Fails on a
// vertex number outside 1..length(vect)/3, S = 0 or a triangle without area. Twin:
// eval_conv_mesh() in hf2glsl/library/convolution.cpp.
float hf_convmeshHF_SUFFIX(float x[HF_LEN_0], float vect[HF_LEN_1], float tri[HF_LEN_2],
                           float s[HF_LEN_3], float t) {
    vec3 p = hf_point(x);
    int vertex_count = HF_LEN_1 / 3;
    float f = 0.0;
    for (int n = 0; n < HF_LEN_3; ++n) {
        vec3 corner[3];
        for (int j = 0; j < 3; ++j) {
            float index = tri[3 * n + j];
            if (!(index >= 1.0 && index < float(vertex_count) + 1.0)) {
                hf_fail();
                return 0.0;
            }
            int first = 3 * (int(index) - 1);
            corner[j] = vec3(vect[first], vect[first + 1], vect[first + 2]);
        }
        if (s[n] == 0.0) {
            hf_fail();
            return 0.0;
        }
        bool degenerate = false;
        f += hf_conv_triangle_kernel(p, corner[0], corner[1], corner[2], s[n], degenerate);
        if (degenerate) {
            hf_fail();
            return 0.0;
        }
    }
    return f - t;
}
