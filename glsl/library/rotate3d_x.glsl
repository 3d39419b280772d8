// hfRotate3DX(xt, theta): inverse rotation about x by theta (radians).
float hf_rotate3dxHF_SUFFIX(inout float xt[HF_LEN_0], float theta) {
    vec3 p = hf_rotate_x(vec3(xt[0], xt[1], xt[2]), theta);
    xt[0] = p.x;
    xt[1] = p.y;
    xt[2] = p.z;
    return 1.0;
}
