// hfA_NoiseG(x, freq, phase): Gardner's series at x[1..3] (0 past its end).
// Twin: eval_noise_g() in hf2glsl/library/attributes.cpp.
float hf_a_noisegHF_SUFFIX(float x[HF_LEN_0], float freq, float phase) {
    vec3 p = vec3(HF_LEN_0 > 0 ? x[0] : 0.0, HF_LEN_0 > 1 ? x[1] : 0.0,
                  HF_LEN_0 > 2 ? x[2] : 0.0);
    return hf_a_gardner_noise(p, freq, phase);
}
