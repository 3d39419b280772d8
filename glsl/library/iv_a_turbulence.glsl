// Interval form of hfA_Turbulence: 0 where every freq is below 1 (the loop never runs), else
// unknown (a coarse form).
// A coarse sound form; the point form is a_turbulence.glsl (twin of attributes.cpp's interval
// forms, which are exact at single numbers).
vec2 hf_a_turbulence_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 freq) {
    return freq.y < 1.0 ? vec2(0.0) : hf_interval_unknown();
}
