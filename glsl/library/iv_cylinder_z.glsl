// Interval form of hfCylinderZ (docs/interval.md). Twin: iv_cylinder_z() in
// hf2glsl/library/primitives.cpp.
vec2 hf_cylinderz_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 r) {
    return hf_iv_cylinder_value(hf_iv_sub(x[0], center[0]), hf_iv_sub(x[1], center[1]), r);
}
