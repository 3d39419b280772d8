// The Bernstein bases hfBezierVolume's interval form keeps per axis (iv_bezier_volume.glsl), in
// a file of their own: a template file is copied once per instance, and a model with two
// volumes of different lengths would define them twice. Twin: iv_bernstein_bases() in
// hf2glsl/library/primitives.cpp.
// requires: iv_shapes.glsl

const int k_bezier_cached_size = 16;

// B_i^{size - 1}(t) for i < size; the elements after them are not written (the sums read
// none: each loop of hf_iv_nested_sum stops at its size).
void hf_iv_bernstein_bases(int size, vec2 t, out vec2 bases[k_bezier_cached_size]) {
    for (int i = 0; i < size; ++i) {
        bases[i] = hf_iv_bernstein(i, size - 1, t);
    }
}
