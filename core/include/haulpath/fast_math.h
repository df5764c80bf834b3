#pragma once
// atan2 and acos for the geometry's hot paths. libm's atan2 is exact to the last
// bit and costs about 20-30 ns; Dubins queries run millions of times a second
// while a user drags, and 1e-15 rad is far below the 1e-9 rad the paths need.
#include <array>
#include <cmath>

namespace haulpath {

namespace fast_math_detail {
// atan(k/16) for k = 0..16.
extern const std::array<double, 17> kAtanTable;
}  // namespace fast_math_detail

// atan2(y, x) in [-pi, pi], absolute error below 1e-15 rad; atan2(0, 0) = 0.
inline double fast_atan2(double y, double x) {
    constexpr double kPiD = 3.14159265358979323846;
    // Branch-free: the octant choices are arithmetic, since the signs of random
    // queries defeat branch prediction.
    const double ax = std::fabs(x), ay = std::fabs(y);
    const double num = ax < ay ? ax : ay;
    const double den = ax < ay ? ay : ax;
    const double steep = ay > ax ? 1.0 : 0.0;
    const double behind = x < 0.0 ? 1.0 : 0.0;
    // atan(z) = atan(c) + atan((z - c) / (1 + z c)) with c the nearest sixteenth,
    // leaving |w| <= 1/32, where five terms of the series are exact to 1e-18.
    const double z = num / (den + (den == 0.0 ? 1.0 : 0.0));
    const int k = static_cast<int>(z * 16.0 + 0.5);
    const double c = k * (1.0 / 16.0);
    const double w = (z - c) / (1.0 + z * c);
    const double w2 = w * w;
    const double series =
        w * (1.0 + w2 * (-1.0 / 3.0 + w2 * (1.0 / 5.0 + w2 * (-1.0 / 7.0 + w2 * (1.0 / 9.0 + w2 * (-1.0 / 11.0))))));
    double a = fast_math_detail::kAtanTable[k] + series;
    a = steep * (0.5 * kPiD) + (1.0 - 2.0 * steep) * a;
    a = behind * kPiD + (1.0 - 2.0 * behind) * a;
    return std::copysign(a, y);
}

// acos(c) for c in [-1, 1] (clamped), through the same atan.
inline double fast_acos(double c) {
    c = c < -1.0 ? -1.0 : (c > 1.0 ? 1.0 : c);
    return fast_atan2(std::sqrt((1.0 - c) * (1.0 + c)), c);
}

struct SinCos {
    double sin, cos;
};

// sin and cos together, absolute error below 1e-15 for |x| < 1e5 (libm beyond):
// Cody-Waite reduction to |r| <= pi/4 with a two-part pi/2, then the Taylor
// series to r^15 and r^16. libm's sincos costs about 18 ns on headings in
// [0, 2*pi), the Dubins solver's largest fixed cost.
inline SinCos fast_sincos(double x) {
    if (!(std::fabs(x) < 1e5)) return {std::sin(x), std::cos(x)};
    // pi/2 = kPio2Hi + kPio2Lo, kPio2Hi with 33 significant bits so that
    // k * kPio2Hi is exact.
    constexpr double kPio2Hi = 1.57079632673412561417e+00;
    constexpr double kPio2Lo = 6.07710050650619224932e-11;
    constexpr double kTwoOverPi = 0.63661977236758134308;
    // Round to nearest by adding and removing 1.5 * 2^52 (no libm call).
    constexpr double kRoundMagic = 6755399441055744.0;
    const double kf = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;
    const double r = (x - kf * kPio2Hi) - kf * kPio2Lo;
    const double r2 = r * r;
    const double s = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                     r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0))))))));
    const double c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                     r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0 +
                     r2 * (1.0 / 20922789888000.0))))))));
    // Quadrant k mod 4 rotates (s, c) by k quarter turns.
    const long q = static_cast<long>(kf) & 3;
    const bool swap = q & 1;
    const double sin_x = swap ? c : s, cos_x = swap ? s : c;
    return {(q & 2) ? -sin_x : sin_x, ((q + 1) & 2) ? -cos_x : cos_x};
}

// Rough atan2 for bounds: one division, absolute error below kRoughAtanErrRad.
constexpr double kRoughAtanErrRad = 2e-3;
inline double rough_atan2(double y, double x) {
    constexpr double kPiD = 3.14159265358979323846;
    const double ax = std::fabs(x), ay = std::fabs(y);
    const double num = ax < ay ? ax : ay;
    const double den = ax < ay ? ay : ax;
    const double steep = ay > ax ? 1.0 : 0.0;
    const double behind = x < 0.0 ? 1.0 : 0.0;
    const double z = num / (den + (den == 0.0 ? 1.0 : 0.0));
    // Rajan, Wang, Inkol and Joyal (2006): a quadratic correction to pi/4 z,
    // good to 1.5e-3 rad on [0, 1].
    double a = z * (0.25 * kPiD - (z - 1.0) * (0.2447 + 0.0663 * z));
    a = steep * (0.5 * kPiD) + (1.0 - 2.0 * steep) * a;
    a = behind * kPiD + (1.0 - 2.0 * behind) * a;
    return std::copysign(a, y);
}

// Rough acos for bounds: absolute error below kRoughAcosErrRad (Abramowitz and
// Stegun 4.4.45, error 7e-5 rad, mirrored for negative arguments).
constexpr double kRoughAcosErrRad = 1e-4;
inline double rough_acos(double c) {
    constexpr double kPiD = 3.14159265358979323846;
    const double a = std::fmin(std::fabs(c), 1.0);
    const double r = std::sqrt(1.0 - a) * (1.5707288 + a * (-0.2121144 + a * (0.0742610 - 0.0187293 * a)));
    return c < 0.0 ? kPiD - r : r;
}

}  // namespace haulpath
