// Interval form of hfSphere (docs/interval.md): R^2 - |p - c|^2 with a square per axis, exact
// up to rounding. Twin: iv_sphere() in hf2glsl/library/primitives.cpp.
vec2 hf_sphere_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 r) {
    return hf_iv_sub(hf_iv_square(r), hf_iv_sum_of_squares(hf_iv_sub(x[0], center[0]),
                                                           hf_iv_sub(x[1], center[1]),
                                                           hf_iv_sub(x[2], center[2])));
}
