// Interval form of hfSpaceMapCubic (docs/interval.md): each displacement's weight decreases in
// |e|^2, bounded at the ends of its interval. Needs single-number source, target and b. Twin:
// iv_space_map_cubic() in hf2glsl/library/transformations.cpp.
vec2 hf_spacemapcubic_ivHF_SUFFIX(inout vec2 xt[HF_LEN_0], vec2 source[HF_LEN_1], vec2 target[HF_LEN_2],
                          vec2 b[HF_LEN_3]) {
    mat3x2 p = mat3x2(xt[0], xt[1], xt[2]);
    for (int k = 0; k < HF_LEN_1 / 3; ++k) {
        p = hf_iv_space_map_step(p, mat3x2(target[3 * k], target[3 * k + 1], target[3 * k + 2]),
                                 mat3x2(source[3 * k], source[3 * k + 1], source[3 * k + 2]),
                                 mat3x2(b[3 * k], b[3 * k + 1], b[3 * k + 2]), true);
    }
    xt[0] = p[0];
    xt[1] = p[1];
    xt[2] = p[2];
    return vec2(1.0);
}
