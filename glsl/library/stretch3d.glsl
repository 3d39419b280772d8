// hfStretch3D(xt, x0, sx, sy, sz): X_i = x0_i + (X_i - x0_i) / s_i.
float hf_stretch3dHF_SUFFIX(inout float xt[HF_LEN_0], float x0[HF_LEN_1], float sx, float sy,
                            float sz) {
    vec3 p = vec3(xt[0], xt[1], xt[2]);
    vec3 c = vec3(x0[0], x0[1], x0[2]);
    xt[0] = c.x + hf_divide(p.x - c.x, sx);
    xt[1] = c.y + hf_divide(p.y - c.y, sy);
    xt[2] = c.z + hf_divide(p.z - c.z, sz);
    return 1.0;
}
