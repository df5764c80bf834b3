// The reversing a turntable removes, against counts worked by hand from
// phases set by the test (a reverse in one run, a three-point turn in two),
// and on the demo against its paths' reverse sections: every trip reversing
// in reverses once, over the length of its reverse section.
#include <doctest/doctest.h>

#include <string>

#include "haulpath/decision/reversing_exposure.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"
#include "test_files.h"

using namespace haulpath;

namespace {

Phase phase(PhaseKind kind, Gear gear, double distance_m, double duration_s) {
    Phase p;
    p.kind = kind;
    p.gear = gear;
    p.distance_m = distance_m;
    p.duration_s = duration_s;
    return p;
}

const Phase kForward = phase(PhaseKind::Cruise, Gear::Forward, 100.0, 30.0);
const Phase kStop = phase(PhaseKind::GearChange, Gear::Reverse, 0.0, 2.0);
const Phase kTip = phase(PhaseKind::Tip, Gear::Forward, 0.0, 40.0);

}  // namespace

TEST_CASE("reversing a year, worked by hand: a reverse in one run, a three-point turn in two") {
    Solution solution;
    solution.annual.trips = 1000.0;  // 500 a route
    RouteResult a, b;
    a.pair = b.pair = "West";
    a.dump = "Front";
    b.dump = "Rear";
    a.turntable.phases = b.turntable.phases = {kForward, phase(PhaseKind::Rotate, Gear::Forward, 0.0, 20.0), kTip, kForward};
    // 5 + 20 + 5 m in reverse over 3 + 8 + 3 s: one movement.
    a.reverse.phases = {kForward, kStop, phase(PhaseKind::Accelerate, Gear::Reverse, 5.0, 3.0),
                        phase(PhaseKind::Cruise, Gear::Reverse, 20.0, 8.0), phase(PhaseKind::Cruise, Gear::Reverse, 0.0, 0.0),
                        phase(PhaseKind::Decelerate, Gear::Reverse, 5.0, 3.0), kTip, kForward};
    // 10 m back, a stop, 5 m on, 10 m back: two movements.
    b.reverse.phases = {kForward, kStop, phase(PhaseKind::Cruise, Gear::Reverse, 10.0, 6.0), kStop,
                        phase(PhaseKind::Cruise, Gear::Forward, 5.0, 3.0), kStop,
                        phase(PhaseKind::Cruise, Gear::Reverse, 10.0, 6.0), kTip, kForward};
    solution.routes = {a, b};
    // The reversing variant of the first route crosses below the angle.
    solution.turntable_crossings.per_route_flagged = {0, 0};
    solution.reverse_crossings.per_route_flagged = {1, 0};
    const ReversingExposure e = reversing_exposure(solution);
    CHECK(e.turntable.trips_per_year == doctest::Approx(1000.0));
    CHECK(e.turntable.reversing_movements_per_year == 0.0);
    CHECK(e.turntable.reversing_km_per_year == 0.0);
    // 500 x 1 + 500 x 2 movements; 500 x 30 m + 500 x 20 m; 500 x 14 s + 500 x 12 s.
    CHECK(e.reverse.reversing_movements_per_year == doctest::Approx(1500.0));
    CHECK(e.reverse.reversing_km_per_year == doctest::Approx(25.0));
    CHECK(e.reverse.reversing_h_per_year == doctest::Approx(500.0 * 26.0 / 3600.0));
    REQUIRE(e.reverse.trips_past_flagged_crossing_per_year);
    CHECK(*e.reverse.trips_past_flagged_crossing_per_year == doctest::Approx(500.0));
    CHECK(*e.turntable.trips_past_flagged_crossing_per_year == 0.0);
    CHECK(reversing_line(e) == "A turntable removes 1,500 reversing movements and 25 km of reversing a year.");

    // A route left out is not counted; crossings not looked for are not known.
    solution.routes[1].error = "reversing: no clear path";
    solution.reverse_crossings.not_found = "more routes than crossings are looked for among";
    const ReversingExposure left = reversing_exposure(solution);
    CHECK(left.reverse.reversing_movements_per_year == doctest::Approx(500.0));
    CHECK_FALSE(left.reverse.trips_past_flagged_crossing_per_year);
}

TEST_CASE("on the demo every trip reversing in reverses once, over its reverse section's length") {
    const Scene scene = load_project(test::kDemo).scene;
    const Solution solution = solve(scene);
    const ReversingExposure e = reversing_exposure(solution);
    double trips = 0.0, reverse_km = 0.0;
    for (const RouteResult& route : solution.routes) {
        const double route_trips = solution.annual.trips / static_cast<double>(solution.routes.size());
        trips += route_trips;
        for (const Section& section : route.reverse.sections)
            if (section.gear == Gear::Reverse) reverse_km += route_trips * section.path.length_m() / 1000.0;
    }
    CHECK(e.reverse.reversing_movements_per_year == doctest::Approx(trips));
    CHECK(e.reverse.reversing_movements_per_year == doctest::Approx(119355.0));
    CHECK(e.reverse.reversing_km_per_year == doctest::Approx(reverse_km).epsilon(1e-9));
    CHECK(e.turntable.reversing_movements_per_year == 0.0);
    CHECK(reversing_line(e).rfind("A turntable removes 119,355 reversing movements and ", 0) == 0);
}
