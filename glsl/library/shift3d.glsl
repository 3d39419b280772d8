// hfShift3D(xt, dx, dy, dz): X -= dx, Y -= dy, Z -= dz (the object moves by +d).
float hf_shift3dHF_SUFFIX(inout float xt[HF_LEN_0], float dx, float dy, float dz) {
    vec3 p = vec3(xt[0], xt[1], xt[2]) - vec3(dx, dy, dz);
    xt[0] = p.x;
    xt[1] = p.y;
    xt[2] = p.z;
    return 1.0;
}
