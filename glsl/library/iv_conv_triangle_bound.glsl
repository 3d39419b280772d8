// One triangle's s^3-scaled kernel over a box (docs/interval.md): s^3 area [k(r_max), k(r_min)]
// with r_min below the distance of every box point to the triangle (through its plane and its
// bounding sphere about the centroid) and r_max above the largest distance to a vertex, and the
// value at the box's centre plus or minus the kernel's slope times the half-diagonal. Fails (all
// points) for a triangle without area. Twin: iv_triangle_kernel() in
// hf2glsl/library/convolution.cpp.
// requires: conv_triangle_kernel.glsl
vec2 hf_iv_triangle_kernel(vec2 x[3], vec3 a1, vec3 a2, vec3 a3, float s) {
    vec3 c = hf_iv_box_centre(x);
    float h = hf_iv_box_half_diagonal(x);
    bool degenerate = false;
    float centre_value = hf_conv_triangle_kernel(c, a1, a2, a3, s, degenerate);
    if (degenerate) {
        hf_fail();
        return vec2(0.0);
    }
    vec3 normal = cross(a2 - a1, a3 - a1);
    float area = 0.5 * length(normal);
    float plane = abs(dot(c - a1, normal / (2.0 * area)));
    vec3 middle = (a1 + a2 + a3) / 3.0;
    float radius = max(max(length(a1 - middle), length(a2 - middle)), length(a3 - middle));
    float r_min = max(max(0.0, plane - h), length(c - middle) - radius - h);
    float r_max = max(max(length(c - a1), length(c - a2)), length(c - a3)) + h;
    float scale = s * s * s * area;
    vec2 r = hf_iv_with_slope(hf_iv_mul(vec2(scale), hf_iv_cauchy_kernel(r_min, r_max, s)),
                              centre_value, abs(scale) * hf_iv_kernel_slope(r_min, r_max, s), h);
    return hf_iv_widen_by(r, 1024.0 * abs(scale));
}
