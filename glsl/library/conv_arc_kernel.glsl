// Pieces of hfConvArc. Twin: rotate_about() and arc_kernel() in
// hf2glsl/library/convolution.cpp.

// Degrees to radians with the reference's pi (hfConvArc.c: PI 3.141592).
const float HF_CONV_DEGREE = 3.141592 / 180.0;

// v rotated by the angle with cosine cos_a and sine sin_a about the unit axis k, as the
// reference's Rodrigues matrix does.
vec3 hf_conv_rotate_about(vec3 k, float cos_a, float sin_a, vec3 v) {
    float t = 1.0 - cos_a;
    return vec3(dot(vec3(cos_a + k.x * k.x * t, -k.z * sin_a + k.x * k.y * t,
                         k.y * sin_a + k.z * k.x * t),
                    v),
                dot(vec3(k.z * sin_a + k.x * k.y * t, cos_a + k.y * k.y * t,
                         -k.x * sin_a + k.y * k.z * t),
                    v),
                dot(vec3(-k.y * sin_a + k.z * k.x * t, k.x * sin_a + k.y * k.z * t,
                         cos_a + k.z * k.z * t),
                    v));
}

// The Cauchy kernel integrated over the angle (radians, not arc length) along the arc of radius
// r in the local plane z = 0 that starts on local +x and sweeps toward +y through theta, at the
// local point q. P2 is the factored form of the reference's polynomial and f1 its sum with the
// factor x cancelled (see arc_kernel() for why).
float hf_conv_arc_kernel(vec3 q, float r, float s, float theta) {
    float s2 = s * s;
    float a = 2.0 * r * s2;
    float rho2 = q.x * q.x + q.y * q.y;
    float rho = sqrt(rho2);
    float b = 1.0 + r * r * s2 + s2 * (rho2 + q.z * q.z);
    float p2 = -(1.0 + s2 * ((r - rho) * (r - rho) + q.z * q.z)) *
               (1.0 + s2 * ((r + rho) * (r + rho) + q.z * q.z));
    float p1 = sqrt(-p2);
    float p3 = p1 * p2;
    float cos_t = cos(theta);
    float sin_t = sin(theta);
    float f1 = a * (b * q.y * (cos_t - 1.0) + a * rho2 * sin_t - b * q.x * sin_t) /
               (p2 * (a * q.x - b) * (a * (q.x * cos_t + q.y * sin_t) - b));
    float f2 = 2.0 * b *
               (atan(-a * q.y / p1) + atan((a * q.y - (a * q.x + b) * tan(theta / 2.0)) / p1)) /
               p3;
    return f1 + f2;
}
