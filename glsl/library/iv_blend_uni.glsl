// Interval form of hfBlendUni (docs/interval.md). Twin: iv_blend_uni() in
// hf2glsl/library/blends.cpp.
vec2 hf_blenduni_ivHF_SUFFIX(vec2 f1, vec2 f2, vec2 a0, vec2 a1, vec2 a2) {
    return hf_iv_add(hf_iv_set_union(f1, f2), hf_iv_blend_bump(f1, f2, a0, a1, a2));
}
