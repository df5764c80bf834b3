// The speed chart model every chart draws, and axis ticks bounded by the page
// whatever the magnitudes.
#include <cmath>

#include "haulpath/report/chart_axis.h"
#include "haulpath/trip/speed_trace.h"
#include "test_support.h"

using namespace haulpath;

namespace {

Phase timed(PhaseKind kind, Gear gear, double duration_s, double start_mps, double end_mps) {
    Phase p;
    p.kind = kind;
    p.gear = gear;
    p.duration_s = duration_s;
    p.start_speed_mps = start_mps;
    p.end_speed_mps = end_mps;
    return p;
}

}  // namespace

TEST_CASE("a trip's trace: two corners a phase, reverse below zero, bands for phases that last") {
    // Braking from 10 km/h to rest in 1.54 s, a still zero-length phase, reversing
    // up to 2.5 km/h, then tipping for 40 s.
    const std::vector<Phase> phases = {
        timed(PhaseKind::Decelerate, Gear::Forward, 1.54, 10.0 / 3.6, 0.0),
        timed(PhaseKind::Rotate, Gear::Forward, 0.0, 0.0, 0.0),
        timed(PhaseKind::Accelerate, Gear::Reverse, 1.39, 0.0, 2.5 / 3.6),
        timed(PhaseKind::Tip, Gear::Forward, 40.0, 0.0, 0.0),
    };
    const SpeedTrace trace = speed_trace(phases);
    REQUIRE(trace.points.size() == 8);
    CHECK(trace.points[0].time_s == 0.0);
    CHECK(trace.points[0].speed_kmh == doctest::Approx(10.0));
    CHECK(trace.points[1].time_s == doctest::Approx(1.54));
    CHECK(trace.points[1].speed_kmh == doctest::Approx(0.0));
    CHECK(trace.points[5].speed_kmh == doctest::Approx(-2.5));
    CHECK(trace.total_s == doctest::Approx(42.93));
    REQUIRE(trace.bands.size() == 3);  // the zero-length rotation has no band
    CHECK(trace.bands[1].start_s == doctest::Approx(1.54));
    CHECK(trace.bands[1].end_s == doctest::Approx(2.93));
    CHECK(band_is_reversing(trace.bands[1]));
    CHECK_FALSE(band_is_reversing(trace.bands[0]));
    CHECK_FALSE(band_is_reversing({0.0, 1.0, PhaseKind::Decelerate, Gear::Reverse}));
}

TEST_CASE("nice steps are 1, 2 or 5 times a power of ten") {
    CHECK(nice_step(7.3) == 5.0);
    CHECK(nice_step(19.9) == 10.0);
    CHECK(nice_step(20.0) == 20.0);
    CHECK(nice_step(0.034) == doctest::Approx(0.02));
    CHECK(nice_step(1e300) == doctest::Approx(1e300));
}

TEST_CASE("ticks stay within their count for any span, from micro-seconds to 1e300 s") {
    for (double span : {1e-9, 0.5, 1.0, 43.0, 251.6, 999.0, 3600.0, 1e6, 1.23e15, 1e300}) {
        for (int max_ticks : {4, 5, 12, 40}) {
            CAPTURE(span);
            CAPTURE(max_ticks);
            const std::vector<double> ticks = axis_ticks(span, max_ticks);
            REQUIRE(ticks.size() >= 2);
            CHECK(static_cast<int>(ticks.size()) <= max_ticks);
            CHECK(ticks.front() == 0.0);
            CHECK(ticks.back() <= span * (1.0 + 1e-9));
            const double step = ticks[1] - ticks[0];
            const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
            CHECK((std::fabs(mantissa - 1.0) < 1e-6 || std::fabs(mantissa - 2.0) < 1e-6 ||
                   std::fabs(mantissa - 5.0) < 1e-6));
        }
    }
    CHECK(axis_ticks(43.0, 2).size() <= 4);
    CHECK(axis_ticks(0.0, 10).empty());
    CHECK(axis_ticks(NAN, 10).empty());
    CHECK(axis_ticks(INFINITY, 10).empty());
    // A 250 s trip over a dozen labels: every 50 s.
    CHECK(axis_ticks(250.0, 12) == std::vector<double>{0.0, 50.0, 100.0, 150.0, 200.0, 250.0});
}
