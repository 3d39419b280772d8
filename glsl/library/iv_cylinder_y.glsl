// Interval form of hfCylinderY (docs/interval.md). Twin: iv_cylinder_y() in
// hf2glsl/library/primitives.cpp.
vec2 hf_cylindery_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 center[HF_LEN_1], vec2 r) {
    return hf_iv_cylinder_value(hf_iv_sub(x[0], center[0]), hf_iv_sub(x[2], center[2]), r);
}
