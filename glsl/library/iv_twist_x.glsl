// Interval form of hfTwistX (docs/interval.md). Twin: iv_twist_x() in
// hf2glsl/library/transformations.cpp.
vec2 hf_twistx_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 c1, vec2 c2, vec2 theta1,
                          vec2 theta2) {
    vec2 theta = hf_iv_twist_angle(xt[0], c1, c2, theta1, theta2);
    mat2 r = hf_iv_rotate_pair(xt[1], xt[2], theta);
    xt[1] = r[0];
    xt[2] = r[1];
    return vec2(1.0);
}
