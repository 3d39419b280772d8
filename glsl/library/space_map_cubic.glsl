// hfSpaceMapCubic(xt, source, target, b): K = len(source) / 3 displacements, applied one after
// the other, with the cubic fall-off (1 - rho)^3 / (1 + rho) cut at rho = 1.
float hf_spacemapcubicHF_SUFFIX(inout float xt[HF_LEN_0], float source[HF_LEN_1],
                                float target[HF_LEN_2], float b[HF_LEN_3]) {
    vec3 p = vec3(xt[0], xt[1], xt[2]);
    for (int k = 0; k < HF_LEN_1 / 3; ++k) {
        int i = 3 * k;
        vec3 to = vec3(target[i], target[i + 1], target[i + 2]);
        vec3 delta = to - vec3(source[i], source[i + 1], source[i + 2]);
        vec3 e = hf_space_map_e(p, to, delta, vec3(b[i], b[i + 1], b[i + 2]));
        float rho = length(e);
        if (rho <= 1.0) {
            p -= (1.0 - rho) * (1.0 - rho) * (1.0 - rho) / (1.0 + rho) * delta;
        }
    }
    xt[0] = p.x;
    xt[1] = p.y;
    xt[2] = p.z;
    return 1.0;
}
