// hfBlendInt(f1, f2, a0, a1, a2): intersection with a displacement bump.
float hf_blendintHF_SUFFIX(float f1, float f2, float a0, float a1, float a2) {
    return hf_set_intersection(f1, f2) + hf_blend_bump(f1, f2, a0, a1, a2);
}
