// perlin.h's noise3 (hfA_NoiseP, hfA_Turbulence) over the tables of perlin_tables.glsl.
// Twin: perlin_noise3() in hf2glsl/library/attributes.cpp.

// One coordinate's place in the lattice: the reference's t = v + 4096, cell (int)t & 255 and
// r0 = t - (int)t. Rounding t to float would keep only 2^-11 of the fraction, so the whole part
// and the fraction of v are taken apart (whole + 4096 is exact for every float in range): (int)
// truncates, which floors for t >= 0 and ceils below. Beyond int (NaN too) (int)t is INT_MIN, as
// x86-64 gives it.
void hf_perlin_lattice(float v, out int cell, out float r0) {
    if (v >= -2147487744.0 && v < 2147479552.0) {
        float whole = v >= -4096.0 ? floor(v) : ceil(v);
        cell = int(whole + 4096.0) & 255;
        r0 = v - whole;
    } else {
        cell = 0;
        r0 = (v + 4096.0) + 2147483648.0;
    }
}

// perlin.h's at3: the gradient of lattice point k dotted with (rx, ry, rz).
float hf_perlin_dot(int k, float rx, float ry, float rz) {
    vec3 q = hf_perlin_gradient[k & 255];
    return rx * q.x + ry * q.y + rz * q.z;
}

float hf_perlin_s_curve(float t) {
    return t * t * (3.0 - 2.0 * t);
}

float hf_perlin_lerp(float t, float a, float b) {
    return a + t * (b - a);
}

float hf_perlin_noise3(vec3 v) {
    int bx0, by0, bz0;
    float rx0, ry0, rz0;
    hf_perlin_lattice(v.x, bx0, rx0);
    hf_perlin_lattice(v.y, by0, ry0);
    hf_perlin_lattice(v.z, bz0, rz0);
    int bx1 = (bx0 + 1) & 255;
    int by1 = (by0 + 1) & 255;
    int bz1 = (bz0 + 1) & 255;
    float rx1 = rx0 - 1.0;
    float ry1 = ry0 - 1.0;
    float rz1 = rz0 - 1.0;
    int i = hf_perlin_permutation[bx0];
    int j = hf_perlin_permutation[bx1];
    int b00 = hf_perlin_permutation[(i + by0) & 255];
    int b10 = hf_perlin_permutation[(j + by0) & 255];
    int b01 = hf_perlin_permutation[(i + by1) & 255];
    int b11 = hf_perlin_permutation[(j + by1) & 255];
    float t = hf_perlin_s_curve(rx0);
    float sy = hf_perlin_s_curve(ry0);
    float sz = hf_perlin_s_curve(rz0);
    float a = hf_perlin_lerp(t, hf_perlin_dot(b00 + bz0, rx0, ry0, rz0),
                             hf_perlin_dot(b10 + bz0, rx1, ry0, rz0));
    float b = hf_perlin_lerp(t, hf_perlin_dot(b01 + bz0, rx0, ry1, rz0),
                             hf_perlin_dot(b11 + bz0, rx1, ry1, rz0));
    float c = hf_perlin_lerp(sy, a, b);
    a = hf_perlin_lerp(t, hf_perlin_dot(b00 + bz1, rx0, ry0, rz1),
                       hf_perlin_dot(b10 + bz1, rx1, ry0, rz1));
    b = hf_perlin_lerp(t, hf_perlin_dot(b01 + bz1, rx0, ry1, rz1),
                       hf_perlin_dot(b11 + bz1, rx1, ry1, rz1));
    float d = hf_perlin_lerp(sy, a, b);
    return hf_perlin_lerp(sz, c, d);
}
