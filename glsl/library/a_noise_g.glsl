// hfA_NoiseG(x, freq, phase): Gardner's series at x[1..3] (0 past its end), a product of three
// terms of magnitude at most 2.17/1.17, mapped onto [0, 1].
// Twin: eval_noise_g() in hf2glsl/library/attributes.cpp.
float hf_a_noisegHF_SUFFIX(float x[HF_LEN_0], float freq, float phase) {
    vec3 p = vec3(HF_LEN_0 > 0 ? x[0] : 0.0, HF_LEN_0 > 1 ? x[1] : 0.0,
                  HF_LEN_0 > 2 ? x[2] : 0.0) * freq;
    vec3 s = sin(p);
    float a1d = 1.0 / 1.17;
    vec3 s2 = a1d * sin(p / 1.35 + phase * s.zxy);
    float product = (s.x + s2.x) * (s.y + s2.y) * (s.z + s2.z);
    float c = 2.17 / 1.17;
    float c_min = -c * c * c;
    return (product - c_min) / (-2.0 * c_min);
}
