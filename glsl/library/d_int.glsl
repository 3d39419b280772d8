// hfDInt(f1, f2, r, alpha): SARDEF intersection. Twin: eval_d_int() in
// hf2glsl/library/distance.cpp.
float hf_dintHF_SUFFIX(float f1, float f2, float r, float alpha) {
    return hf_sardef_intersection(f1, f2, r, alpha);
}
