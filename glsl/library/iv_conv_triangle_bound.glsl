// One triangle's s^3-scaled kernel over a box (docs/interval.md): s^3 area [k(r_max), k(r_min)]
// with r_min below the distance of every box point to the triangle (through its plane and its
// bounding sphere about the centroid) and r_max above the largest distance to a vertex, the
// upper bound at most the kernel's integral over the whole plane, and the value at the box's
// centre plus or minus the slope times the half-diagonal, the slope at most area max |k'| and
// the plane's integral of |k'|. Fails (all points) for a triangle without area. Twin:
// iv_triangle_kernel() in hf2glsl/library/convolution.cpp.
// requires: conv_triangle_kernel.glsl

// The integral of k over a plane at distance d from the point (plane_kernel_integral in
// convolution.cpp), made 1e-4 larger for float rounding.
float hf_iv_plane_kernel_integral(float d, float s) {
    return 1.0001 * 3.14159265 / (s * s * (1.0 + s * s * d * d));
}

// The integral of |k'| over a plane at distance d (plane_kernel_slope in convolution.cpp), made
// 1e-4 larger for float rounding.
float hf_iv_plane_kernel_slope(float d, float s) {
    float b = abs(s) * d;
    float q = 1.0 + b * b;
    return 1.0001 * 3.14159265 / abs(s) * (1.57079633 - atan(b) - b * (b * b - 1.0) / (q * q));
}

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
    float plane_min = max(0.0, plane - h);
    vec2 kernel = hf_iv_cauchy_kernel(r_min, r_max, s);
    vec2 integral =
        vec2(area * kernel.x, min(area * kernel.y, hf_iv_plane_kernel_integral(plane_min, s)));
    float slope = min(area * hf_iv_kernel_slope(r_min, r_max, s),
                      hf_iv_plane_kernel_slope(plane_min, s));
    float cube = s * s * s;
    vec2 r = hf_iv_with_slope(hf_iv_mul(vec2(cube), integral), centre_value, abs(cube) * slope, h);
    return hf_iv_widen_by(r, 1024.0 * abs(scale));
}
