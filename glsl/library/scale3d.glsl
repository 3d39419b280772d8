// hfScale3D(xt, sx, sy, sz): X /= sx, Y /= sy, Z /= sz (the object grows by s).
float hf_scale3dHF_SUFFIX(inout float xt[HF_LEN_0], float sx, float sy, float sz) {
    vec3 p = vec3(xt[0], xt[1], xt[2]);
    xt[0] = hf_divide(p.x, sx);
    xt[1] = hf_divide(p.y, sy);
    xt[2] = hf_divide(p.z, sz);
    return 1.0;
}
