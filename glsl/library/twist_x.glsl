// hfTwistX(xt, c1, c2, theta1, theta2): inverse rotation about x by the angle interpolated
// along x.
float hf_twistxHF_SUFFIX(inout float xt[HF_LEN_0], float c1, float c2, float theta1,
                        float theta2) {
    vec3 p = vec3(xt[0], xt[1], xt[2]);
    float theta = hf_twist_angle(p.x, c1, c2, theta1, theta2);
    p = hf_rotate_x(p, theta);
    xt[0] = p.x;
    xt[1] = p.y;
    xt[2] = p.z;
    return 1.0;
}
