// C(deg, i) (1 - t)^(deg - i) t^i for whole 0 <= i <= deg, without pow: t may lie outside
// [0, 1]. Twin: bernstein() in hf2glsl/library/primitives.cpp.

float hf_bernstein(int i, int deg, float t) {
    float value = 1.0;
    for (int q = 1; q <= i; ++q) {
        value *= float(deg - i + q) / float(q) * t;
    }
    for (int q = 0; q < deg - i; ++q) {
        value *= 1.0 - t;
    }
    return value;
}
