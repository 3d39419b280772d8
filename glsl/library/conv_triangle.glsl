// hfConvTriangle(x, vect, S, T): the triangle kernel summed over the triangles of vect (nine
// elements each), minus T. Fails on S = 0 or a triangle without area. Twin:
// eval_conv_triangle() in hf2glsl/library/convolution.cpp.
float hf_convtriangleHF_SUFFIX(float x[HF_LEN_0], float vect[HF_LEN_1], float s[HF_LEN_2],
                               float t) {
    vec3 p = hf_point(x);
    float f = 0.0;
    for (int n = 0; n < HF_LEN_2; ++n) {
        if (s[n] == 0.0) {
            hf_fail();
            return 0.0;
        }
        int first = 9 * n;
        bool degenerate = false;
        f += hf_conv_triangle_kernel(p, vec3(vect[first], vect[first + 1], vect[first + 2]),
                                     vec3(vect[first + 3], vect[first + 4], vect[first + 5]),
                                     vec3(vect[first + 6], vect[first + 7], vect[first + 8]),
                                     s[n], degenerate);
        if (degenerate) {
            hf_fail();
            return 0.0;
        }
    }
    return f - t;
}
