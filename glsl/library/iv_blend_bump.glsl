// The displacement of the blends over intervals (docs/interval.md). Twin: iv_blend_bump() in
// hf2glsl/library/blends.cpp.
vec2 hf_iv_blend_bump(vec2 f1, vec2 f2, vec2 a0, vec2 a1, vec2 a2) {
    vec2 s1 = hf_iv_divide(f1, a1);
    vec2 s2 = hf_iv_divide(f2, a2);
    // The denominator is at least 1: the point form's plain division never fails.
    return hf_iv_divide(a0, hf_iv_add(hf_iv_add(vec2(1.0), hf_iv_square(s1)), hf_iv_square(s2)));
}
