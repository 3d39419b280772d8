// Interval form of hfDUni(f1, f2, r, alpha), the SARDEF union (docs/interval.md):
// the hull of the branches a box can take (iv_sardef.glsl). Twin: iv_d_uni() in
// hf2glsl/library/distance.cpp.
vec2 hf_duni_ivHF_SUFFIX(vec2 f1, vec2 f2, vec2 r, vec2 alpha) {
    return hf_iv_sardef_union(f1, f2, r, alpha);
}
