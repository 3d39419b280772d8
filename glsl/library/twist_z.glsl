// hfTwistZ(xt, c1, c2, theta1, theta2): inverse rotation about z by the angle interpolated
// along z.
float hf_twistzHF_SUFFIX(inout float xt[HF_LEN_0], float c1, float c2, float theta1,
                        float theta2) {
    vec3 p = vec3(xt[0], xt[1], xt[2]);
    float theta = hf_twist_angle(p.z, c1, c2, theta1, theta2);
    p = hf_rotate_z(p, theta);
    xt[0] = p.x;
    xt[1] = p.y;
    xt[2] = p.z;
    return 1.0;
}
