// hfNoiseG(x, amp, freq, phase): Gardner's solid noise at the raw point (no centre).
float hf_noisegHF_SUFFIX(float x[HF_LEN_0], float amp, float freq, float phase) {
    vec3 p = hf_point(x);
    vec3 s = sin(freq * p);
    float amp2 = amp / 1.17;
    float gx = amp * s.x + amp2 * sin(freq * p.x / 1.35 + phase * s.z);
    float gy = amp * s.y + amp2 * sin(freq * p.y / 1.35 + phase * s.x);
    float gz = amp * s.z + amp2 * sin(freq * p.z / 1.35 + phase * s.y);
    return gx * gy * gz;
}
