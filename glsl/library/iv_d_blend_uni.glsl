// Interval form of hfDBlendUni(f1, f2, r) (docs/interval.md): the hull of the branches a box can
// take (iv_sardef.glsl). Twin: iv_d_blend_uni() in hf2glsl/library/distance.cpp.
vec2 hf_dblenduni_ivHF_SUFFIX(vec2 f1, vec2 f2, vec2 r) {
    return hf_iv_sardef_stripe_blend(f1, f2, r, -1.0, hf_dblenduniHF_SUFFIX(f1.x, f2.x, r.x));
}
