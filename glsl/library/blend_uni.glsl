// hfBlendUni(f1, f2, a0, a1, a2): union with a displacement bump.
float hf_blenduniHF_SUFFIX(float f1, float f2, float a0, float a1, float a2) {
    return hf_set_union(f1, f2) + hf_blend_bump(f1, f2, a0, a1, a2);
}
