// Interval form of hfNoiseG (docs/interval.md): the formula over intervals. Twin: iv_noise_g()
// in hf2glsl/library/primitives.cpp.
vec2 hf_noiseg_ivHF_SUFFIX(vec2 x[HF_LEN_0], vec2 amp, vec2 freq, vec2 phase) {
    vec2 sx = hf_iv_sin(hf_iv_mul(freq, x[0]));
    vec2 sy = hf_iv_sin(hf_iv_mul(freq, x[1]));
    vec2 sz = hf_iv_sin(hf_iv_mul(freq, x[2]));
    vec2 amp2 = hf_iv_divide(amp, vec2(1.17));
    vec2 gx = hf_iv_add(hf_iv_mul(amp, sx),
                        hf_iv_mul(amp2, hf_iv_sin(hf_iv_add(
                                            hf_iv_divide(hf_iv_mul(freq, x[0]), vec2(1.35)),
                                            hf_iv_mul(phase, sz)))));
    vec2 gy = hf_iv_add(hf_iv_mul(amp, sy),
                        hf_iv_mul(amp2, hf_iv_sin(hf_iv_add(
                                            hf_iv_divide(hf_iv_mul(freq, x[1]), vec2(1.35)),
                                            hf_iv_mul(phase, sx)))));
    vec2 gz = hf_iv_add(hf_iv_mul(amp, sz),
                        hf_iv_mul(amp2, hf_iv_sin(hf_iv_add(
                                            hf_iv_divide(hf_iv_mul(freq, x[2]), vec2(1.35)),
                                            hf_iv_mul(phase, sy)))));
    return hf_iv_mul(hf_iv_mul(gx, gy), gz);
}
