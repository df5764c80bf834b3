#include "haulpath/geom/geometry.h"
#include "haulpath/geom/path.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

TEST_CASE("bearings are clockwise from north, headings counter-clockwise from east") {
    CHECK(heading_from_bearing_rad(0.0) == doctest::Approx(kHalfPi));
    CHECK(heading_from_bearing_rad(90.0) == doctest::Approx(0.0));
    CHECK(heading_from_bearing_rad(180.0) == doctest::Approx(1.5 * kPi));
    CHECK(heading_from_bearing_rad(270.0) == doctest::Approx(kPi));
    CHECK(bearing_deg_from_heading(kHalfPi) == doctest::Approx(0.0));
    CHECK(bearing_deg_from_heading(0.0) == doctest::Approx(90.0));
    CHECK(bearing_deg_from_heading(-kHalfPi) == doctest::Approx(180.0));
    Rng rng(7);
    for (int i = 0; i < 1000; ++i) {
        const double b = rng.uniform(0.0, 360.0);
        CHECK(bearing_deg_from_heading(heading_from_bearing_rad(b)) == doctest::Approx(b).epsilon(1e-12));
    }
}

TEST_CASE("angles wrap into their stated intervals") {
    for (double a : {-20.0, -kTwoPi, -kPi, -1e-18, 0.0, 1.0, kPi, kTwoPi, 7.0, 100.0}) {
        const double w2 = wrap_two_pi(a);
        CHECK(w2 >= 0.0);
        CHECK(w2 < kTwoPi);
        CHECK(std::fabs(std::remainder(w2 - a, kTwoPi)) < 1e-12);
        const double w1 = wrap_pi(a);
        CHECK(w1 > -kPi);
        CHECK(w1 <= kPi);
    }
    CHECK(wrap_pi(kPi) == doctest::Approx(kPi));
    // A turn a hair short of a full turn is a rounding error, not a loop.
    CHECK(wrap_turn_rad(-1e-14) == 0.0);
    CHECK(ccw_angle_rad({1.0, 0.0}, {1.0, -1e-16}) == 0.0);
    CHECK(ccw_angle_rad({1.0, 0.0}, {0.0, 1.0}) == doctest::Approx(kHalfPi));
    CHECK(ccw_angle_rad({1.0, 0.0}, {0.0, -1.0}) == doctest::Approx(1.5 * kPi));
}

TEST_CASE("segments move the truck as a driver expects") {
    const double r = 10.0;
    const Pose east{0.0, 0.0, 0.0};
    // A forward left quarter turn ends up and to the left, facing north.
    CHECK_POSE_REACHED(drive(east, Steer::Left, kHalfPi * r, r), (Pose{10.0, 10.0, kHalfPi}));
    CHECK_POSE_REACHED(drive(east, Steer::Right, kHalfPi * r, r), (Pose{10.0, -10.0, 1.5 * kPi}));
    // Reversing while steering left (relative to the facing direction) backs the
    // truck onto the same left circle, turning it clockwise.
    CHECK_POSE_REACHED(drive(east, Steer::Left, kHalfPi * r, r, Gear::Reverse), (Pose{-10.0, 10.0, 1.5 * kPi}));
    CHECK_POSE_REACHED(drive(east, Steer::Straight, 5.0, r, Gear::Reverse), (Pose{-5.0, 0.0, 0.0}));
}

TEST_CASE("a path reports its form, length, end pose and samples") {
    Path path;
    path.start = {0.0, 0.0, 0.0};
    path.turning_radius_m = 10.0;
    path.push(Steer::Left, Gear::Forward, 5.0);
    path.push(Steer::Straight, Gear::Forward, 0.0);  // dropped: zero length
    path.push(Steer::Straight, Gear::Forward, 20.0);
    path.push(Steer::Right, Gear::Reverse, 3.0);
    CHECK(path.segments.size() == 3);
    CHECK(path.form() == "LS|R");
    CHECK(path.length_m() == doctest::Approx(28.0));
    CHECK(path.length_m(Gear::Reverse) == doctest::Approx(3.0));
    const std::vector<Pose> points = path.sample(1.0);
    CHECK_POSE_REACHED(points.front(), path.start);
    CHECK_POSE_REACHED(points.back(), path.end_pose());
    for (size_t i = 1; i < points.size(); ++i) CHECK(position_error_m(points[i - 1], points[i]) <= 1.0 + 1e-9);
    CHECK(points.size() == 5 + 20 + 3 + 1);
}

TEST_CASE("the fast trigonometry is as exact as libm to 1e-15") {
    Rng rng(8);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        const double x = i % 4 ? rng.uniform(-20.0, 20.0) : rng.uniform(-1e5, 1e5);
        const SinCos sc = fast_sincos(x);
        worst = std::fmax(worst, std::fabs(sc.sin - std::sin(x)));
        worst = std::fmax(worst, std::fabs(sc.cos - std::cos(x)));
        const double y = rng.uniform(-1.0, 1.0) * (i % 3 ? 1.0 : 1e-9), z = rng.uniform(-1.0, 1.0);
        worst = std::fmax(worst, std::fabs(fast_atan2(y, z) - std::atan2(y, z)));
        worst = std::fmax(worst, std::fabs(fast_acos(z) - std::acos(z)));
    }
    CHECK(worst < 1e-15);
    CHECK(fast_atan2(0.0, 0.0) == 0.0);
    CHECK(fast_atan2(0.0, -1.0) == doctest::Approx(kPi));
    CHECK(fast_acos(1.0) == 0.0);
    CHECK(fast_acos(-1.0) == doctest::Approx(kPi));
}

TEST_CASE("the two-lane trigonometry gives the scalar results in each lane") {
    Rng rng(9);
    for (int i = 0; i < 100000; ++i) {
        const double x0 = rng.uniform(-20.0, 20.0), x1 = i % 7 ? rng.uniform(-20.0, 20.0) : rng.uniform(-2e5, 2e5);
        const SinCosLanes sc = fast_sincos(Lanes{x0, x1});
        const SinCos a = fast_sincos(x0), b = fast_sincos(x1);
        CHECK(sc.sin[0] == a.sin);
        CHECK(sc.cos[0] == a.cos);
        CHECK(sc.sin[1] == b.sin);
        CHECK(sc.cos[1] == b.cos);
        // Every octant, exact sixteenths (ties in the table choice) and zeros.
        const double y = i % 5 ? rng.uniform(-1.0, 1.0) : (i % 33 - 16) / 16.0;
        const double z = i % 11 ? rng.uniform(-1.0, 1.0) : (i % 3 == 0 ? 0.0 : (i % 3 == 1 ? -0.0 : 1.0));
        const Lanes t = fast_atan2(Lanes{y, z}, Lanes{z, y});
        CHECK(t[0] == fast_atan2(y, z));
        CHECK(t[1] == fast_atan2(z, y));
    }
    CHECK(fast_atan2(Lanes{0.0, -0.0}, Lanes{0.0, 0.0})[0] == 0.0);
    CHECK(fast_atan2(Lanes{0.0, 0.0}, Lanes{-1.0, -0.0})[0] == doctest::Approx(kPi));
}
