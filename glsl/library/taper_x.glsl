// hfTaperX(xt, c1, c2, s1, s2): y and z divided by the factor interpolated along x.
float hf_taperxHF_SUFFIX(inout float xt[HF_LEN_0], float c1, float c2, float s1, float s2) {
    vec3 p = vec3(xt[0], xt[1], xt[2]);
    float s = hf_taper_scale(p.x, c1, c2, s1, s2);
    p.y /= s;
    p.z /= s;
    xt[0] = p.x;
    xt[1] = p.y;
    xt[2] = p.z;
    return 1.0;
}
