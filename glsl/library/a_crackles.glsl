// hfA_Crackles(x, attributes, freq, input_attr, input_map): first input_attr[n+1] = 1.1 (n the
// keys of input_map; the reference's write one element past the attributes, dropped past
// input_attr's end), then for each band key[i] <= noise < key[i+1] of pattern.h's Crackles noise
// at x[1..3], attributes = entry i of input_attr (0 past its end); the last band that holds it
// wins. The keys and entries are read at each step (they may be the attributes themselves); 1.
// Twin: eval_crackles() in hf2glsl/library/attributes.cpp.
float hf_a_cracklesHF_SUFFIX(float x[HF_LEN_0], inout float attributes[HF_LEN_1], float freq,
                             inout float input_attr[HF_LEN_3], float input_map[HF_LEN_4]) {
    vec3 p = vec3(0.0);
    for (int k = 0; k < 3 && k < HF_LEN_0; ++k) {
        p[k] = x[k];
    }
    float phase = (sqrt(p.x * p.x) + sqrt(p.y * p.y) + sqrt(p.z * p.z)) / 3.0;
    float sum = -1.0 + hf_a_gardner_noise(p.xxz, freq, phase) * 2.0;
    sum += -1.0 + hf_a_gardner_noise(p.yyx, freq, phase) * 2.0;
    sum += -1.0 + hf_a_gardner_noise(p.zzy, freq, phase) * 2.0;
    float scaled = (sum - floor(sum)) * 1000.0;
    float cycle_step = (scaled > -2147483649.0 && scaled < 2147483648.0) ? trunc(scaled)
                                                                       : -2147483648.0;
    float noise = (1.0 + sin(cycle_step * 2.0 * 3.14159265358979 / 1000.0)) / 2.0;
    int past = HF_LEN_4; // not a constant index: out of range it must not compile as one
    if (past < HF_LEN_3) {
        input_attr[past] = 1.1;
    }
    for (int i = 0; i + 1 < HF_LEN_4; ++i) {
        if (noise >= input_map[i] && noise < input_map[i + 1]) {
            for (int j = 0; j < HF_LEN_1; ++j) {
                int k = HF_LEN_1 * i + j;
                attributes[j] = k < HF_LEN_3 ? input_attr[k] : 0.0;
            }
        }
    }
    return 1.0;
}
