// Interval form of hfDInt(f1, f2, r, alpha), the SARDEF intersection (docs/interval.md):
// the hull of the branches a box can take (iv_sardef.glsl). Twin: iv_d_int() in
// hf2glsl/library/distance.cpp.
vec2 hf_dint_ivHF_SUFFIX(vec2 f1, vec2 f2, vec2 r, vec2 alpha) {
    return hf_iv_sardef_intersection(f1, f2, r, alpha);
}
