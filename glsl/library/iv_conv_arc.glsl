// Interval form of hfConvArc (docs/interval.md), with the same updates of angle and theta
// (single numbers). Each arc's kernel integrated over its angle Theta lies in
// Theta [k(r_max), k(r_min)], r_min below the box's distance to the whole circle, r_max above
// its largest distance to the circle, and within the value at the box's centre plus or minus
// the kernel's slope times the half-diagonal. Twin: iv_conv_arc() in
// hf2glsl/library/convolution.cpp.
vec2 hf_convarc_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 radius[HF_LEN_2],
                            inout vec2 theta[HF_LEN_3], vec2 axis[HF_LEN_4],
                            inout vec2 angle[HF_LEN_5], vec2 s[HF_LEN_6], vec2 t) {
    vec3 p = hf_iv_box_centre(x);
    float h = hf_iv_box_half_diagonal(x);
    vec2 f = vec2(0.0);
    for (int n = 0; n < HF_LEN_6; ++n) {
        vec3 c;
        vec3 k;
        if (!hf_iv_point3(center[3 * n], center[3 * n + 1], center[3 * n + 2], c) ||
            !hf_iv_point3(axis[3 * n], axis[3 * n + 1], axis[3 * n + 2], k) ||
            !hf_iv_is_point(radius[n]) || !hf_iv_is_point(theta[n]) ||
            !hf_iv_is_point(angle[n]) || !hf_iv_is_point(s[n])) {
            return hf_iv_no_form();
        }
        float r = radius[n].x; // read where hf_convarc reads it (the arrays may be one)
        float an = angle[n].x + HF_EPS;
        angle[n] = vec2(an);
        k += vec3(HF_EPS);
        float k_length = length(k);
        if (k_length < HF_EPS) {
            k_length = HF_EPS;
        }
        k /= k_length;
        vec3 local = hf_conv_rotate_about(k, cos(HF_CONV_DEGREE * -an), sin(HF_CONV_DEGREE * -an),
                                          p - c);
        float th = min(theta[n].x, 360.0);
        float sweep = th * HF_CONV_DEGREE;
        float centre_value = 0.0;
        if (th > 180.0) {
            vec3 turned = hf_conv_rotate_about(vec3(0.0, 0.0, 1.0), cos(HF_CONV_DEGREE * -180.0),
                                               sin(HF_CONV_DEGREE * -180.0), local);
            centre_value += hf_conv_arc_kernel(turned, r, s[n].x,
                                               (th - 180.0) * HF_CONV_DEGREE);
            th = 180.0;
        }
        centre_value += hf_conv_arc_kernel(local, r, s[n].x, th * HF_CONV_DEGREE);
        theta[n] = vec2(th);
        float rho = length(local.xy);
        float ring = abs(r);
        float near = length(vec2(rho - ring, local.z));
        float far = length(vec2(rho + ring, local.z));
        float r_min = max(0.0, near - h);
        float r_max = far + h;
        vec2 bound = hf_iv_with_slope(
            hf_iv_mul(vec2(sweep), hf_iv_cauchy_kernel(r_min, r_max, s[n].x)), centre_value,
            abs(sweep) * hf_iv_kernel_slope(r_min, r_max, s[n].x), h);
        f = hf_iv_add(f, hf_iv_widen_by(bound, 1024.0 * abs(sweep)));
    }
    return hf_iv_sub(f, t);
}
