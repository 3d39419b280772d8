// hfDEllipsoid(x, center, a, b, c): signed distance to the ellipsoid surface, positive inside,
// by Newton's method on the Lagrange parameter t of the closest point (at most 128 steps, until
// the residual is below 1e-6). Twin: eval_d_ellipsoid() in hf2glsl/library/distance.cpp.
float hf_dellipsoidHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float a, float b,
                             float c) {
    if (abs(a) < HF_EPS || abs(b) < HF_EPS || abs(c) < HF_EPS) {
        return HF_SENTINEL;
    }
    vec3 p = hf_point(x);
    vec3 centre = hf_point(center);
    vec3 d = p - centre;
    vec3 axes2 = vec3(a * a, b * b, c * c);
    vec3 weighted = axes2 * d * d;
    vec3 ratio = d / vec3(a, b, c);
    bool inside = dot(ratio, ratio) < 1.0;
    float t = inside ? 0.0 : max(max(a, b), c) * length(d);
    for (int i = 0; i < 128; ++i) {
        vec3 pqr = vec3(t) + axes2;
        vec3 sq = pqr * pqr;
        float s = sq.x * sq.y * sq.z - weighted.x * sq.y * sq.z - weighted.y * sq.x * sq.z -
                  weighted.z * sq.x * sq.y;
        if (abs(s) < 1e-6) {
            break;
        }
        float pq = pqr.x * pqr.y;
        float pr = pqr.x * pqr.z;
        float qr = pqr.y * pqr.z;
        float ds = 2.0 * (pq * pqr.z * (qr + pr + pq) - weighted.x * qr * (pqr.y + pqr.z) -
                          weighted.y * pr * (pqr.x + pqr.z) - weighted.z * pq * (pqr.x + pqr.y));
        t -= s / ds;
    }
    vec3 closest = (axes2 * p + t * centre) / (vec3(t) + axes2);
    float distance = length(closest - p);
    return inside ? distance : -distance;
}
