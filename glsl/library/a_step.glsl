// hfA_Step(f, a): 0 where f < a, else 1.
// Twin: eval_step() in hf2glsl/library/attributes.cpp.
float hf_a_stepHF_SUFFIX(float f, float a) {
    return f < a ? 0.0 : 1.0;
}
