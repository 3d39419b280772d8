// hfA_SmoothStep(f, a, b): 1 where f > b, 0 where f < a, else t^2 (3 - 2t), t = (f-a)/(b-a).
// Twin: eval_smooth_step() in hf2glsl/library/attributes.cpp.
float hf_a_smoothstepHF_SUFFIX(float f, float a, float b) {
    if (f > b) {
        return 1.0;
    }
    if (f < a) {
        return 0.0;
    }
    float t = (f - a) / (b - a);
    return t * t * (3.0 - 2.0 * t);
}
