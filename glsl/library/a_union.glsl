// hfA_Union(f1, f2, output, input1, input2, operator): the R-union f1 + f2 + sqrt(f1^2 + f2^2),
// returned; where it is > -EPS, output = input1 where only f1 >= 0, input2 where only f2 >= 0,
// else by operator 0: input1, 1: input2, 2: their sum, 3: their minimum, 4: their maximum
// (elementwise, 0 past an input's end; other operators write nothing).
// Twin: eval_union() in hf2glsl/library/attributes.cpp.
float hf_a_unionHF_SUFFIX(float f1, float f2, inout float attributes[HF_LEN_2],
                          float input1[HF_LEN_3], float input2[HF_LEN_4], float op) {
    float result = f1 + f2 + sqrt(f1 * f1 + f2 * f2);
    if (!(result > -HF_EPS)) {
        return result;
    }
    int mode = (op > -2147483649.0 && op < 2147483648.0) ? int(op) : -2147483647 - 1;
    if (f1 >= 0.0 && f2 < 0.0) {
        mode = 0;
    } else if (f2 >= 0.0 && f1 < 0.0) {
        mode = 1;
    }
    for (int i = 0; i < HF_LEN_2; ++i) {
        float c1 = i < HF_LEN_3 ? input1[i] : 0.0;
        float c2 = i < HF_LEN_4 ? input2[i] : 0.0;
        if (mode == 0) {
            attributes[i] = c1;
        } else if (mode == 1) {
            attributes[i] = c2;
        } else if (mode == 2) {
            attributes[i] = c1 + c2;
        } else if (mode == 3) {
            attributes[i] = c1 > c2 ? c2 : c1;
        } else if (mode == 4) {
            attributes[i] = c1 > c2 ? c1 : c2;
        }
    }
    return result;
}
