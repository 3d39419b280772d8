// hfA_Turbulence(x, freq): the sum of |2 noise3(freq x) - 1| / freq while freq >= 1, halving freq
// each time (0 for freq < 1); NaN for freq = +inf, where the reference never returns.
// Twin: eval_turbulence() in hf2glsl/library/attributes.cpp.
float hf_a_turbulenceHF_SUFFIX(float x[HF_LEN_0], float freq) {
    if (isinf(freq) && freq > 0.0) {
        return hf_nan();
    }
    vec3 p = vec3(0.0);
    for (int k = 0; k < 3 && k < HF_LEN_0; ++k) {
        p[k] = x[k];
    }
    float t = 0.0;
    for (; freq >= 1.0; freq /= 2.0) {
        t += abs(2.0 * hf_perlin_noise3(p * freq) - 1.0) / freq;
    }
    return t;
}
