// The SARDEF set operations (Fayolle 2004; the reference's sardf.c: uni_sardef_1, int_sardef_1)
// and the stripe blends they share with hfDBlendUni and hfDBlendInt. Twin: the SARDEF pieces in
// hf2glsl/library/distance.cpp, where the rationale of each is written down.

// |v| below this counts as zero in the SARDEF operations (sardf.c).
const float HF_SARDEF_ZERO = 1e-7;
// Bisection steps of hf_sardef_corner_blend.
const int HF_SARDEF_STEPS = 64;

// 1/t with IEEE semantics at t = 0 (an infinity with the sign of t), which GLSL leaves
// undefined.
float hf_sardef_reciprocal(float t) {
    if (t == 0.0) {
        return uintBitsToFloat((floatBitsToUint(t) & 0x80000000u) | 0x7f800000u);
    }
    return 1.0 / t;
}

// The root (-b - sqrt(b^2 - 4ac)) / (2a) of a d^2 + b d + c, without cancellation.
float hf_sardef_lower_root(float a, float b, float c) {
    float root = sqrt(max(b * b - 4.0 * a * c, 0.0));
    if (b <= 0.0) {
        return 2.0 * c / (-b + root);
    }
    return (-b - root) / (2.0 * a);
}

// The bounded blend for x, y > 0 between the parabolas y = x^2/(4r) and x = y^2/(4r), r > 0:
// d = m^2 with (x, y) on the arc facing the origin of the circle about (c, c), c = 2 sqrt(r) m,
// of radius c - d; m by bisection.
float hf_sardef_corner_blend(float x, float y, float r) {
    float sqrt_r = sqrt(r);
    float lo = max(x, y) / (2.0 * sqrt_r);
    float hi = sqrt(min(x, y));
    for (int i = 0; i < HF_SARDEF_STEPS; ++i) {
        float m = 0.5 * (lo + hi);
        float c = 2.0 * sqrt_r * m;
        if (c - m * m >= length(vec2(x - c, y - c))) {
            lo = m;
        } else {
            hi = m;
        }
    }
    float m = 0.5 * (lo + hi);
    return m * m;
}

// b^2 - 8c of both stripe blends, written as 8 r^2 - 4 (x - y)^2, which it equals: in float,
// b^2 - 8c cancels (b^2 and 8c are about 16 x^2), and for large x and y the difference is rounding
// noise, often negative, which gives 0 where the reference (in double) blends.
float hf_sardef_stripe_discriminant(float x, float y, float r) {
    return 8.0 * r * r - 4.0 * (x - y) * (x - y);
}

// The fixed-radius intersection blend; 0 when there is no root.
float hf_sardef_stripe_intersection(float x, float y, float r) {
    float b = -2.0 * x + 4.0 * r - 2.0 * y;
    float discriminant = hf_sardef_stripe_discriminant(x, y, r);
    if (discriminant >= 0.0) {
        return (-b + sqrt(discriminant)) / 4.0;
    }
    return 0.0;
}

// The fixed-radius union blend; 0 when there is no root.
float hf_sardef_stripe_union(float x, float y, float r) {
    float b = -2.0 * x - 4.0 * r - 2.0 * y;
    float discriminant = hf_sardef_stripe_discriminant(x, y, r);
    if (discriminant >= 0.0) {
        return (-b - sqrt(discriminant)) / 4.0;
    }
    return 0.0;
}

// uni_sardef_1: unbounded blend of angle alpha where both are positive, bounded blend of radius
// r where both are negative, max elsewhere.
float hf_sardef_union(float x, float y, float r, float alpha) {
    if (abs(x) < HF_SARDEF_ZERO && abs(y) < HF_SARDEF_ZERO) {
        return 0.0;
    }
    if (abs(x) < HF_SARDEF_ZERO && y > 0.0) {
        return y;
    }
    if (abs(x) < HF_SARDEF_ZERO && y < 0.0) {
        return 0.0;
    }
    if (abs(y) < HF_SARDEF_ZERO && x > 0.0) {
        return x;
    }
    if (abs(y) < HF_SARDEF_ZERO && x < 0.0) {
        return 0.0;
    }
    if (abs(y) > HF_SARDEF_ZERO && abs(x) > HF_SARDEF_ZERO) {
        if (y > 0.0 && x < 0.0) {
            return y;
        }
        if (x > 0.0 && y < 0.0) {
            return x;
        }
        if (x > 0.0 && y > 0.0) {
            float t = tan(alpha);
            float g = hf_sardef_reciprocal(t);
            float gt = x / y;
            if (gt < g && gt > t) {
                return hf_sardef_lower_root(t * t + 2.0 * t - 1.0, -2.0 * t * (x + y),
                                            x * x + y * y);
            }
            if (gt >= g) {
                return x;
            }
            if (gt <= t) {
                return y;
            }
        }
        if (x < 0.0 && y < 0.0) {
            float lim = (x + 2.0 * r) * (x + 2.0 * r) + (y + 2.0 * r) * (y + 2.0 * r);
            if (x >= -r || y >= -r || (x >= -2.0 * r && y >= -2.0 * r && lim >= r * r)) {
                float xx = -x * x / (4.0 * r);
                float yy = -y * y / (4.0 * r);
                if (x <= yy && y <= xx) {
                    return -hf_sardef_corner_blend(-x, -y, r);
                }
                if (y > xx) {
                    return y;
                }
                if (yy < x) {
                    return x;
                }
            } else {
                if (y <= x + r && y >= x - r) {
                    return hf_sardef_stripe_union(x, y, r);
                }
                if (y < x - r) {
                    return x;
                }
                if (y > x + r) {
                    return y;
                }
            }
        }
    }
    return 0.0;
}

// int_sardef_1: bounded blend of radius r where both are positive, unbounded blend of angle
// alpha where both are negative, min elsewhere.
float hf_sardef_intersection(float x, float y, float r, float alpha) {
    if (abs(x) < HF_SARDEF_ZERO && abs(y) < HF_SARDEF_ZERO) {
        return 0.0;
    }
    if (abs(y) < HF_SARDEF_ZERO && x > 0.0) {
        return 0.0;
    }
    if (abs(y) < HF_SARDEF_ZERO && x < 0.0) {
        return x;
    }
    if (abs(x) < HF_SARDEF_ZERO && y > 0.0) {
        return 0.0;
    }
    if (abs(x) < HF_SARDEF_ZERO && y < 0.0) {
        return y;
    }
    if (abs(y) > HF_SARDEF_ZERO && abs(x) > HF_SARDEF_ZERO) {
        if (x < 0.0 && y > 0.0) {
            return x;
        }
        if (y < 0.0 && x > 0.0) {
            return y;
        }
        if (x > 0.0 && y > 0.0) {
            float lim = (x - 2.0 * r) * (x - 2.0 * r) + (y - 2.0 * r) * (y - 2.0 * r);
            if (x <= r || y <= r || (x <= 2.0 * r && y <= 2.0 * r && lim >= r * r)) {
                float xx = x * x / (4.0 * r);
                float yy = y * y / (4.0 * r);
                if (xx <= y && yy <= x) {
                    return hf_sardef_corner_blend(x, y, r);
                }
                if (xx > y) {
                    return y;
                }
                if (yy > x) {
                    return x;
                }
            } else {
                if (y <= x + r && y >= x - r) {
                    return hf_sardef_stripe_intersection(x, y, r);
                }
                if (y < x - r) {
                    return y;
                }
                if (y > x + r) {
                    return x;
                }
            }
        }
        if (x < 0.0 && y < 0.0) {
            float t = tan(alpha);
            float g = hf_sardef_reciprocal(t);
            float gt = x / y;
            if (gt < g && gt > t) {
                return hf_sardef_lower_root(1.0 - t * t - 2.0 * t, 2.0 * t * (x + y),
                                            -x * x - y * y);
            }
            if (gt >= g) {
                return x;
            }
            if (gt <= t) {
                return y;
            }
        }
    }
    return 0.0;
}
