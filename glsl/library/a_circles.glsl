// hfA_Circles(x, attributes, input_attr, input_map): as hfA_Crackles with pattern.h's
// ConcentriqueCircle, |x[1..3]| modulo 1, and the first band that holds it; 1.
// Twin: eval_circles() in hf2glsl/library/attributes.cpp.
float hf_a_circlesHF_SUFFIX(float x[HF_LEN_0], inout float attributes[HF_LEN_1],
                            inout float input_attr[HF_LEN_2], float input_map[HF_LEN_3]) {
    vec3 p = vec3(0.0);
    for (int k = 0; k < 3 && k < HF_LEN_0; ++k) {
        p[k] = x[k];
    }
    float noise = fract(sqrt(p.x * p.x + p.y * p.y + p.z * p.z)); // fmod(d, 1) for d >= 0
    int past = HF_LEN_3; // not a constant index: out of range it must not compile as one
    if (past < HF_LEN_2) {
        input_attr[past] = 1.1;
    }
    for (int i = 0; i + 1 < HF_LEN_3; ++i) {
        if (noise >= input_map[i] && noise < input_map[i + 1]) {
            for (int j = 0; j < HF_LEN_1; ++j) {
                int k = HF_LEN_1 * i + j;
                attributes[j] = k < HF_LEN_2 ? input_attr[k] : 0.0;
            }
            break;
        }
    }
    return 1.0;
}
