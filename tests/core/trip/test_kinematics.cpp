#include "haulpath/trip/speed_profile.h"

#include <cmath>

#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

// Table 1: 10 km/h forward, 2.5 km/h reverse, 0.5 m/s^2 up, 1.8 m/s^2 down.
const LinearLimits kForward{10.0 / 3.6, 0.5, 1.8};
const LinearLimits kReverse{2.5 / 3.6, 0.5, 1.8};

double duration_s(const std::vector<Phase>& phases) {
    double t = 0.0;
    for (const Phase& p : phases) t += p.duration_s;
    return t;
}

double distance_m(const std::vector<Phase>& phases) {
    double d = 0.0;
    for (const Phase& p : phases) d += p.distance_m;
    return d;
}

}  // namespace

TEST_CASE("turntable rotation with Table 1's 6 deg/s and 1.2 deg/s^2") {
    const double w = rad_from_deg(6.0), a = rad_from_deg(1.2);
    // 5 s to reach 6 deg/s covering 15 deg, the same to stop: 90 deg is 5 + 10 + 5 s.
    CHECK(rotation_time_s(rad_from_deg(90.0), w, a) == doctest::Approx(20.0));
    // 180 deg: 5 + 150/6 + 5 s.
    CHECK(rotation_time_s(rad_from_deg(180.0), w, a) == doctest::Approx(35.0));
    // 30 deg is exactly the two ramps; below it the profile is triangular.
    CHECK(rotation_time_s(rad_from_deg(30.0), w, a) == doctest::Approx(10.0));
    CHECK(rotation_time_s(rad_from_deg(20.0), w, a) == doctest::Approx(2.0 * std::sqrt(20.0 / 1.2)));
    CHECK(rotation_time_s(0.0, w, a) == 0.0);
}

TEST_CASE("inbound: full speed at the entry, braking to a stop at the dump") {
    const std::vector<Phase> p = drive_phases(100.0, Boundary::FullSpeed, Boundary::Rest, kForward, Gear::Forward, true);
    REQUIRE(p.size() == 2);
    CHECK(p[0].kind == PhaseKind::Cruise);
    CHECK(p[1].kind == PhaseKind::Decelerate);
    // Braking from 2.778 m/s at 1.8 m/s^2 takes 1.543 s over 2.143 m.
    CHECK(p[1].distance_m == doctest::Approx(2.143347).epsilon(1e-6));
    CHECK(p[1].duration_s == doctest::Approx(1.543210).epsilon(1e-6));
    CHECK(p[0].duration_s == doctest::Approx(97.856653 / (10.0 / 3.6)).epsilon(1e-6));
    CHECK(p[0].loaded);
}

TEST_CASE("a section too short to brake from full speed is entered slower") {
    const std::vector<Phase> p = drive_phases(1.0, Boundary::FullSpeed, Boundary::Rest, kForward, Gear::Forward, true);
    REQUIRE(p.size() == 1);
    CHECK(p[0].kind == PhaseKind::Decelerate);
    CHECK(p[0].start_speed_mps == doctest::Approx(std::sqrt(3.6)));
    CHECK(p[0].duration_s == doctest::Approx(std::sqrt(2.0 / 1.8)));
}

TEST_CASE("outbound: from rest, leaving at up to full speed") {
    const std::vector<Phase> full = drive_phases(100.0, Boundary::Rest, Boundary::FullSpeed, kForward, Gear::Forward, false);
    REQUIRE(full.size() == 2);
    CHECK(full[0].kind == PhaseKind::Accelerate);
    CHECK(full[0].duration_s == doctest::Approx(5.555556).epsilon(1e-6));
    CHECK(full[0].distance_m == doctest::Approx(7.716049).epsilon(1e-6));
    // 4 m is too short to reach 10 km/h: 4 s of acceleration, leaving at 2 m/s.
    const std::vector<Phase> part = drive_phases(4.0, Boundary::Rest, Boundary::FullSpeed, kForward, Gear::Forward, false);
    REQUIRE(part.size() == 1);
    CHECK(part[0].duration_s == doctest::Approx(4.0));
    CHECK(part[0].end_speed_mps == doctest::Approx(2.0));
}

TEST_CASE("reversing from rest to rest: trapezoidal, or triangular when short") {
    const std::vector<Phase> p = drive_phases(10.0, Boundary::Rest, Boundary::Rest, kReverse, Gear::Reverse, true);
    REQUIRE(p.size() == 3);
    CHECK(p[0].duration_s == doctest::Approx(1.388889).epsilon(1e-6));
    CHECK(p[2].duration_s == doctest::Approx(0.385802).epsilon(1e-6));
    CHECK(duration_s(p) == doctest::Approx(1.388889 + 0.385802 + 9.383788 / (2.5 / 3.6)).epsilon(1e-6));
    for (const Phase& phase : p) CHECK(phase.gear == Gear::Reverse);

    const std::vector<Phase> tri = drive_phases(0.3, Boundary::Rest, Boundary::Rest, kReverse, Gear::Reverse, true);
    REQUIRE(tri.size() == 2);
    const double peak = std::sqrt(2.0 * 0.3 * 0.5 * 1.8 / 2.3);
    CHECK(tri[0].end_speed_mps == doctest::Approx(peak));
    CHECK(duration_s(tri) == doctest::Approx(peak / 0.5 + peak / 1.8));
}

TEST_CASE("profiles never go negative or NaN and always cover the section") {
    Rng rng(61);
    for (int i = 0; i < 5000; ++i) {
        const double length = i % 10 == 0 ? 0.0 : std::pow(10.0, rng.uniform(-9.0, 3.5));
        for (Boundary s : {Boundary::FullSpeed, Boundary::Rest})
            for (Boundary e : {Boundary::FullSpeed, Boundary::Rest}) {
                const std::vector<Phase> p = drive_phases(length, s, e, kForward, Gear::Forward, true);
                CHECK(distance_m(p) == doctest::Approx(length > kLengthEpsM ? length : 0.0).epsilon(1e-9));
                for (const Phase& phase : p) {
                    CHECK(std::isfinite(phase.duration_s));
                    CHECK(phase.duration_s > 0.0);
                    CHECK(phase.start_speed_mps >= 0.0);
                    CHECK(phase.end_speed_mps <= kForward.max_speed_mps + 1e-12);
                }
            }
    }
}
