// The SARDEF operations at points (sardf.c); the rationale of each piece is written down here.
// Twin: glsl/library/sardef.glsl.

#include "hf2glsl/library/sardef.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace hf::library {
namespace {

using glm::dvec2;

/// Bisection steps of corner_blend: enough to reach the last bit of a double.
constexpr int k_sardef_steps = 64;

/// The root (-b - sqrt(b^2 - 4ac)) / (2a) of a d^2 + b d + c that the reference takes,
/// evaluated as 2c / (-b + sqrt(b^2 - 4ac)) when b <= 0, which avoids its cancellation (a = 0
/// at alpha = 22.5 degrees). A discriminant below 0 from rounding counts as 0.
double lower_root(double a, double b, double c) {
    const double root = std::sqrt(std::max(b * b - 4.0 * a * c, 0.0));
    if (b <= 0.0) {
        return 2.0 * c / (-b + root);
    }
    return (-b - root) / (2.0 * a);
}

/// The bounded SARDEF blend for x, y > 0 between the parabolas y = x^2/(4r) and x = y^2/(4r),
/// r > 0: the value d = m^2 for which (x, y) lies on the arc, facing the origin, of the circle
/// about (c, c), c = 2 sqrt(r) m, of radius c - d (it touches the lines x = d and y = d on those
/// parabolas).
///
/// Rationale: the reference solves the squared circle condition, the quartic
/// m^4 - 4 sqrt(r) m^3 - 4 r m^2 + 4 sqrt(r) (x + y) m - (x^2 + y^2) = 0, with a general quartic
/// solver and takes its second root. Between m = max(x, y)/(2 sqrt(r)) (centre level with the
/// point: condition >= 0 inside the parabolas) and m = sqrt(min(x, y)) (point on the line
/// x = d or y = d: condition <= 0) the condition changes sign at that root, so bisection finds
/// it without a quartic solver.
double corner_blend(double x, double y, double r) {
    const double sqrt_r = std::sqrt(r);
    double lo = std::max(x, y) / (2.0 * sqrt_r);
    double hi = std::sqrt(std::min(x, y));
    for (int i = 0; i < k_sardef_steps; ++i) {
        const double m = 0.5 * (lo + hi);
        const double c = 2.0 * sqrt_r * m;
        if (c - m * m >= glm::length(dvec2(x - c, y - c))) {
            lo = m;
        } else {
            hi = m;
        }
    }
    const double m = 0.5 * (lo + hi);
    return m * m;
}

} // namespace

double sardef_reciprocal(double t) {
    if (t == 0.0) {
        return std::copysign(std::numeric_limits<double>::infinity(), t);
    }
    return 1.0 / t;
}

/// The fixed-radius intersection blend: d with (x - d - r)^2 + (y - d - r)^2 = r^2 (the larger
/// root); 0 when there is none, as in the reference.
double stripe_intersection(double x, double y, double r) {
    const double b = -2.0 * x + 4.0 * r - 2.0 * y;
    const double c = x * x + y * y + r * r - 2.0 * x * r - 2.0 * y * r;
    const double discriminant = b * b - 8.0 * c;
    if (discriminant >= 0.0) {
        return (-b + std::sqrt(discriminant)) / 4.0;
    }
    return 0.0;
}

/// The fixed-radius union blend: d with (x - d + r)^2 + (y - d + r)^2 = r^2 (the smaller root);
/// 0 when there is none, as in the reference.
double stripe_union(double x, double y, double r) {
    const double b = -2.0 * x - 4.0 * r - 2.0 * y;
    const double c = x * x + y * y + r * r + 2.0 * x * r + 2.0 * y * r;
    const double discriminant = b * b - 8.0 * c;
    if (discriminant >= 0.0) {
        return (-b - std::sqrt(discriminant)) / 4.0;
    }
    return 0.0;
}

/// uni_sardef_1: unbounded blend of angle alpha where both are positive, bounded blend of
/// radius r where both are negative, max elsewhere.
double sardef_union(double x, double y, double r, double alpha) {
    if (std::abs(x) < k_sardef_zero && std::abs(y) < k_sardef_zero) {
        return 0.0;
    }
    if (std::abs(x) < k_sardef_zero && y > 0.0) {
        return y;
    }
    if (std::abs(x) < k_sardef_zero && y < 0.0) {
        return 0.0;
    }
    if (std::abs(y) < k_sardef_zero && x > 0.0) {
        return x;
    }
    if (std::abs(y) < k_sardef_zero && x < 0.0) {
        return 0.0;
    }
    if (std::abs(y) > k_sardef_zero && std::abs(x) > k_sardef_zero) {
        if (y > 0.0 && x < 0.0) {
            return y;
        }
        if (x > 0.0 && y < 0.0) {
            return x;
        }
        if (x > 0.0 && y > 0.0) {
            const double t = std::tan(alpha);
            const double g = sardef_reciprocal(t);
            const double gt = x / y;
            if (gt < g && gt > t) {
                return lower_root(t * t + 2.0 * t - 1.0, -2.0 * t * (x + y), x * x + y * y);
            }
            if (gt >= g) {
                return x;
            }
            if (gt <= t) {
                return y;
            }
        }
        if (x < 0.0 && y < 0.0) {
            const double lim = (x + 2.0 * r) * (x + 2.0 * r) + (y + 2.0 * r) * (y + 2.0 * r);
            if (x >= -r || y >= -r || (x >= -2.0 * r && y >= -2.0 * r && lim >= r * r)) {
                const double xx = -x * x / (4.0 * r);
                const double yy = -y * y / (4.0 * r);
                if (x <= yy && y <= xx) {
                    return -corner_blend(-x, -y, r);
                }
                if (y > xx) {
                    return y;
                }
                if (yy < x) {
                    return x;
                }
            } else {
                if (y <= x + r && y >= x - r) {
                    return stripe_union(x, y, r);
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

/// int_sardef_1: bounded blend of radius r where both are positive, unbounded blend of angle
/// alpha where both are negative, min elsewhere.
double sardef_intersection(double x, double y, double r, double alpha) {
    if (std::abs(x) < k_sardef_zero && std::abs(y) < k_sardef_zero) {
        return 0.0;
    }
    if (std::abs(y) < k_sardef_zero && x > 0.0) {
        return 0.0;
    }
    if (std::abs(y) < k_sardef_zero && x < 0.0) {
        return x;
    }
    if (std::abs(x) < k_sardef_zero && y > 0.0) {
        return 0.0;
    }
    if (std::abs(x) < k_sardef_zero && y < 0.0) {
        return y;
    }
    if (std::abs(y) > k_sardef_zero && std::abs(x) > k_sardef_zero) {
        if (x < 0.0 && y > 0.0) {
            return x;
        }
        if (y < 0.0 && x > 0.0) {
            return y;
        }
        if (x > 0.0 && y > 0.0) {
            const double lim = (x - 2.0 * r) * (x - 2.0 * r) + (y - 2.0 * r) * (y - 2.0 * r);
            if (x <= r || y <= r || (x <= 2.0 * r && y <= 2.0 * r && lim >= r * r)) {
                const double xx = x * x / (4.0 * r);
                const double yy = y * y / (4.0 * r);
                if (xx <= y && yy <= x) {
                    return corner_blend(x, y, r);
                }
                if (xx > y) {
                    return y;
                }
                if (yy > x) {
                    return x;
                }
            } else {
                if (y <= x + r && y >= x - r) {
                    return stripe_intersection(x, y, r);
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
            const double t = std::tan(alpha);
            const double g = sardef_reciprocal(t);
            const double gt = x / y;
            if (gt < g && gt > t) {
                return lower_root(1.0 - t * t - 2.0 * t, 2.0 * t * (x + y), -x * x - y * y);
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

double blend_union(double x, double y, double r) {
    if (y <= x + r && y >= x - r) {
        return stripe_union(x, y, r);
    }
    double d = 0.0;
    if (y < x - r) {
        d = x;
    }
    if (y > x + r) {
        d = y;
    }
    return d;
}

double blend_intersection(double x, double y, double r) {
    if (y <= x + r && y >= x - r) {
        return stripe_intersection(x, y, r);
    }
    double d = 0.0;
    if (y < x - r) {
        d = y;
    }
    if (y > x + r) {
        d = x;
    }
    return d;
}

} // namespace hf::library
