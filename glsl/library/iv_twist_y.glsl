// Interval form of hfTwistY (docs/interval.md). Twin: iv_twist_y() in
// hf2glsl/library/transformations.cpp.
vec2 hf_twisty_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 c1, vec2 c2, vec2 theta1,
                          vec2 theta2) {
    vec2 theta = hf_iv_twist_angle(xt[1], c1, c2, theta1, theta2);
    mat2 r = hf_iv_rotate_pair(xt[2], xt[0], theta);
    xt[2] = r[0];
    xt[0] = r[1];
    return vec2(1.0);
}
