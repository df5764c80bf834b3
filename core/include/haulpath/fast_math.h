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

}  // namespace haulpath
