// Gardner's series at p (hfA_NoiseG, and pattern.h's Noise for hfA_Crackles): a product of three
// terms of magnitude at most 2.17/1.17, mapped onto [0, 1].
// Twin: gardner_noise() in hf2glsl/library/attributes.cpp.
float hf_a_gardner_noise(vec3 p, float freq, float phase) {
    p *= freq;
    vec3 s = sin(p);
    float a1d = 1.0 / 1.17;
    vec3 s2 = a1d * sin(p / 1.35 + phase * s.zxy);
    float product = (s.x + s2.x) * (s.y + s2.y) * (s.z + s2.z);
    float c = 2.17 / 1.17;
    float c_min = -c * c * c;
    return (product - c_min) / (-2.0 * c_min);
}
