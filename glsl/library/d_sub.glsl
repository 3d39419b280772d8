// hfDSub(f1, f2, r, alpha): SARDEF intersection of f1 with -f2. Twin: eval_d_sub() in
// hf2glsl/library/distance.cpp.
float hf_dsubHF_SUFFIX(float f1, float f2, float r, float alpha) {
    return hf_sardef_intersection(f1, -f2, r, alpha);
}
