// hfDEllipsoid(x, center, a, b, c): signed distance to the ellipsoid surface, positive inside,
// by Newton's method on the Lagrange parameter t of the closest point (at most 128 steps, until
// the residual is below 1e-6). In double, as the reference: from the start max(a, b, c) |d|,
// left of the root when a half-axis is negative, the steps wander between the roots, and a float
// iteration ends at another root than the reference's (the value differs by far more than float
// rounding); in double the steps also converge in a few iterations where float ones run all 128.
// Twin: eval_d_ellipsoid() in hf2glsl/library/distance.cpp.
float hf_dellipsoidHF_SUFFIX(float x[HF_LEN_0], float center[HF_LEN_1], float a, float b,
                             float c) {
    if (abs(a) < HF_EPS || abs(b) < HF_EPS || abs(c) < HF_EPS) {
        return HF_SENTINEL;
    }
    dvec3 p = dvec3(hf_point(x));
    dvec3 centre = dvec3(hf_point(center));
    dvec3 d = p - centre;
    dvec3 axes2 = dvec3(double(a) * double(a), double(b) * double(b), double(c) * double(c));
    dvec3 weighted = axes2 * d * d;
    dvec3 ratio = d / dvec3(a, b, c);
    bool inside = dot(ratio, ratio) < 1.0LF;
    double t = inside ? 0.0LF : double(max(max(a, b), c)) * length(d);
    for (int i = 0; i < 128; ++i) {
        dvec3 pqr = dvec3(t) + axes2;
        dvec3 sq = pqr * pqr;
        double s = sq.x * sq.y * sq.z - weighted.x * sq.y * sq.z - weighted.y * sq.x * sq.z -
                   weighted.z * sq.x * sq.y;
        if (abs(s) < 1e-6LF) {
            break;
        }
        double pq = pqr.x * pqr.y;
        double pr = pqr.x * pqr.z;
        double qr = pqr.y * pqr.z;
        double ds = 2.0LF * (pq * pqr.z * (qr + pr + pq) - weighted.x * qr * (pqr.y + pqr.z) -
                             weighted.y * pr * (pqr.x + pqr.z) - weighted.z * pq * (pqr.x + pqr.y));
        t -= s / ds;
    }
    dvec3 closest = (axes2 * p + t * centre) / (dvec3(t) + axes2);
    double distance = length(closest - p);
    return float(inside ? distance : -distance);
}
