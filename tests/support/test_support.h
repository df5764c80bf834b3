#pragma once
// Shared by the core tests: seeded random poses, pose comparison, and brute-force
// oracles that use nothing but `advance` (no closed-form geometry).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "haulpath/geom/path.h"

namespace haulpath::test {

constexpr double kPoseTolM = 1e-6;
constexpr double kHeadingTolRad = 1e-9;

inline double position_error_m(const Pose& a, const Pose& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }
inline double heading_error_rad(const Pose& a, const Pose& b) {
    return std::fabs(wrap_pi(a.heading_rad - b.heading_rad));
}

#define CHECK_POSE_REACHED(actual, expected)                                               \
    do {                                                                                   \
        const ::haulpath::Pose a_ = (actual), e_ = (expected);                             \
        CHECK(::haulpath::test::position_error_m(a_, e_) < ::haulpath::test::kPoseTolM);   \
        CHECK(::haulpath::test::heading_error_rad(a_, e_) < ::haulpath::test::kHeadingTolRad); \
    } while (0)

struct Rng {
    std::mt19937_64 engine;
    explicit Rng(unsigned seed) : engine(seed) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine); }
    Pose pose(double half_extent_m) {
        return {uniform(-half_extent_m, half_extent_m), uniform(-half_extent_m, half_extent_m),
                uniform(0.0, kTwoPi)};
    }
};

// Pose after driving `steer` for `length_m` from `from`, forward or reverse.
inline Pose drive(const Pose& from, Steer steer, double length_m, double r, Gear gear = Gear::Forward) {
    return advance(from, Segment{steer, gear, length_m}, r);
}

// Finds the roots of f on [lo, hi] by scanning `steps` cells for sign changes and
// bisecting each; returns them.
template <class F>
std::vector<double> scan_roots(F f, double lo, double hi, int steps) {
    std::vector<double> roots;
    double x0 = lo, f0 = f(lo);
    for (int i = 1; i <= steps; ++i) {
        const double x1 = lo + (hi - lo) * i / steps;
        const double f1 = f(x1);
        if (f0 == 0.0) roots.push_back(x0);
        else if ((f0 < 0.0) != (f1 < 0.0)) {
            double a = x0, b = x1, fa = f0;
            for (int k = 0; k < 80; ++k) {
                const double m = 0.5 * (a + b);
                const double fm = f(m);
                if ((fa < 0.0) == (fm < 0.0)) { a = m; fa = fm; } else b = m;
            }
            roots.push_back(0.5 * (a + b));
        }
        x0 = x1;
        f0 = f1;
    }
    return roots;
}

}  // namespace haulpath::test
