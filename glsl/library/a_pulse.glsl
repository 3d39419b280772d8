// hfA_Pulse(f, a, b): 1 where a <= f <= b, else 0.
// Twin: eval_pulse() in hf2glsl/library/attributes.cpp.
float hf_a_pulseHF_SUFFIX(float f, float a, float b) {
    return (f < a || f > b) ? 0.0 : 1.0;
}
