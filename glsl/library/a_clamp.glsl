// hfA_Clamp(f, a, b): a where f < a, else b where f > b, else f.
// Twin: eval_clamp() in hf2glsl/library/attributes.cpp.
float hf_a_clampHF_SUFFIX(float f, float a, float b) {
    return f < a ? a : (f > b ? b : f);
}
