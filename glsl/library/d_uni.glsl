// hfDUni(f1, f2, r, alpha): SARDEF union. Twin: eval_d_uni() in hf2glsl/library/distance.cpp.
float hf_duniHF_SUFFIX(float f1, float f2, float r, float alpha) {
    return hf_sardef_union(f1, f2, r, alpha);
}
