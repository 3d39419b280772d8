// requires: core.glsl
// hf_power without a loop, for the interpreter's steps: llvmpipe runs every case of a step for
// every instruction (the op is not known to be the same in all lanes), and a loop there, even
// one that no lane enters, counts one iteration a step against the 65535 iterations an
// invocation's loops may run together (docs/tape.md). The same products as hf_whole_power for
// whole exponents below 2^16; above, the last factor base^(2^16 m) is exp2(m log2 base^(2^16)),
// where hf_whole_power's own squarings have lost float precision already.

float hf_tape_whole_power(float base, float n) {
    // hf_whole_power's products up to n = 4 (calling it would bring its loop along).
    if (n <= 4.0) {
        return n == 0.0 ? 1.0 : n == 1.0 ? base : n == 2.0 ? base * base
             : n == 3.0 ? base * (base * base) : (base * base) * (base * base);
    }
    float result = 1.0;
    // hf_whole_power's loop body 16 times; once n is 0 the steps change nothing.
#define HF_TAPE_SQUARING                                                                           \
    {                                                                                              \
        float half_n = floor(n * 0.5);                                                             \
        result = n - 2.0 * half_n > 0.5 ? result * base : result;                                  \
        base *= base;                                                                              \
        n = half_n;                                                                                \
    }
    HF_TAPE_SQUARING HF_TAPE_SQUARING HF_TAPE_SQUARING HF_TAPE_SQUARING
    HF_TAPE_SQUARING HF_TAPE_SQUARING HF_TAPE_SQUARING HF_TAPE_SQUARING
    HF_TAPE_SQUARING HF_TAPE_SQUARING HF_TAPE_SQUARING HF_TAPE_SQUARING
    HF_TAPE_SQUARING HF_TAPE_SQUARING HF_TAPE_SQUARING HF_TAPE_SQUARING
#undef HF_TAPE_SQUARING
    return n > 0.0 ? result * exp2(n * log2(base)) : result;
}

// hf_power, with hf_tape_whole_power for hf_whole_power.
float hf_tape_power(float a, float b) {
    if (abs(a) < HF_EPS) {
        if (b <= HF_EPS) {
            hf_fail();
        }
        return 0.0;
    }
    if (b - floor(b) < HF_EPS) {
        float value = hf_tape_whole_power(a, hf_round_half_up(abs(b)));
        if (b >= 0.0) {
            return value;
        }
        if (value == 0.0) {
            hf_fail();
            return 0.0;
        }
        return 1.0 / value;
    }
    if (a < 0.0) {
        hf_fail();
        return 0.0;
    }
    return exp(b * log(a));
}
