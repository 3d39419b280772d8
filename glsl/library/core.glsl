// Prelude of every generated shader: run-time error state and the twins of the functions of
// hf2glsl/runtime.hpp (change both together).

const float HF_EPS = 1e-6;
const float HF_SENTINEL = -1111111111111.0;
const int HF_LOOP_CAP = 65000;

// Set when the evaluation met a run-time error; hf_model then returns hf_nan().
bool hf_failed;
// `while` iterations left in this evaluation (hf_model starts it at HF_LOOP_CAP).
int hf_loop_budget;

void hf_fail() {
    hf_failed = true;
}

float hf_nan() {
    return uintBitsToFloat(0x7fc00000u);
}

float hf_round_half_up(float d) {
    float c = ceil(d);
    return (c - d > 0.5) ? c - 1.0 : c;
}

float hf_divide(float a, float b) {
    if (abs(b) < HF_EPS) {
        hf_fail();
        return 0.0;
    }
    return a / b;
}

// base^n for a whole number n >= 0, by squaring; a float n has at most 128 halvings. Up to n = 4
// the same products without the loop: inlined at every `^` with a constant exponent, the loop
// made llvmpipe's compile time grow steeply with the number of powers (14 took seconds).
float hf_whole_power(float base, float n) {
    if (n <= 4.0) {
        return n == 0.0 ? 1.0 : n == 1.0 ? base : n == 2.0 ? base * base
             : n == 3.0 ? base * (base * base) : (base * base) * (base * base);
    }
    float result = 1.0;
    for (int i = 0; i < 128 && n > 0.0; ++i) {
        float half_n = floor(n * 0.5);
        if (n - 2.0 * half_n > 0.5) {
            result *= base;
        }
        base *= base;
        n = half_n;
    }
    return result;
}

float hf_power(float a, float b) {
    if (abs(a) < HF_EPS) {
        if (b <= HF_EPS) {
            hf_fail();
        }
        return 0.0;
    }
    if (b - floor(b) < HF_EPS) {
        float value = hf_whole_power(a, hf_round_half_up(abs(b)));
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

// Twins of ops::set_* (runtime.cpp says why they avoid the textbook formula's cancellation).
float hf_set_union(float f1, float f2) {
    float sum = f1 + f2;
    float root = sqrt(f1 * f1 + f2 * f2);
    return sum >= 0.0 ? sum + root : -2.0 * f1 * f2 / (root - sum);
}

float hf_set_intersection(float f1, float f2) {
    float sum = f1 + f2;
    float root = sqrt(f1 * f1 + f2 * f2);
    return sum <= 0.0 ? sum - root : 2.0 * f1 * f2 / (sum + root);
}

float hf_set_subtraction(float f1, float f2) {
    return hf_set_intersection(f1, -f2);
}

bool hf_truthy(float v) {
    return abs(v) >= HF_EPS;
}

float hf_equal(float a, float b) {
    return abs(a - b) < HF_EPS ? 1.0 : 0.0;
}

float hf_not_equal(float a, float b) {
    return abs(a - b) >= HF_EPS ? 1.0 : 0.0;
}

// 0-based index of the 1-based HyperFun index `e` into an array of `len` elements; fails (and
// gives 0) when round_half_up(e) is outside [1, len].
int hf_index(float e, int len) {
    float r = hf_round_half_up(e);
    if (!(r >= 1.0 && r <= float(len))) {
        hf_fail();
        return 0;
    }
    return int(r) - 1;
}

// A read of a value that was never assigned in this evaluation (the checker marks such reads).
float hf_unassigned() {
    hf_fail();
    return 0.0;
}
