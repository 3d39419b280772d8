// hfA_NoiseP(x): perlin.h's noise3 at x[1..3] (0 past its end).
// Twin: eval_noise_p() in hf2glsl/library/attributes.cpp.
float hf_a_noisepHF_SUFFIX(float x[HF_LEN_0]) {
    vec3 p = vec3(0.0);
    for (int k = 0; k < 3 && k < HF_LEN_0; ++k) {
        p[k] = x[k];
    }
    return hf_perlin_noise3(p);
}
