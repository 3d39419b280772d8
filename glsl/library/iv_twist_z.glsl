// Interval form of hfTwistZ (docs/interval.md). Twin: iv_twist_z() in
// hf2glsl/library/transformations.cpp.
vec2 hf_twistz_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 c1, vec2 c2, vec2 theta1,
                          vec2 theta2) {
    vec2 theta = hf_iv_twist_angle(xt[2], c1, c2, theta1, theta2);
    mat2 r = hf_iv_rotate_pair(xt[0], xt[1], theta);
    xt[0] = r[0];
    xt[1] = r[1];
    return vec2(1.0);
}
