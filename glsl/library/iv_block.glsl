// Interval form of hfBlock (docs/interval.md): each axis's (p - v)(v + e - p) is a parabola
// bounded exactly. Twin: iv_block() in hf2glsl/library/primitives.cpp.
vec2 hf_block_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 vertex[HF_LEN_1], vec2 dx, vec2 dy, vec2 dz) {
    int sentinel = hf_iv_any_sentinel(hf_iv_any_sentinel(hf_iv_negative(dx), hf_iv_negative(dy)),
                                      hf_iv_negative(dz));
    if (sentinel != 0) {
        return hf_iv_sentinel_or(sentinel, vec2(0.0));
    }
    vec2 tx = hf_iv_slab(x[0], vertex[0], hf_iv_add(vertex[0], dx));
    vec2 ty = hf_iv_slab(x[1], vertex[1], hf_iv_add(vertex[1], dy));
    vec2 tz = hf_iv_slab(x[2], vertex[2], hf_iv_add(vertex[2], dz));
    return hf_iv_set_intersection(hf_iv_set_intersection(tx, ty), tz);
}
