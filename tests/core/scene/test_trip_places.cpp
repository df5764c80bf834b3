// A distance along a route variant's whole trip, as the crossings, the canvas
// and the DXF read it: which section it falls in, how far into it, and the
// pose there, against a trip worked by hand.
#include <doctest/doctest.h>

#include <cmath>

#include "haulpath/scene/solution.h"

using haulpath::Gear;
using haulpath::Path;
using haulpath::Pose;
using haulpath::Section;
using haulpath::Steer;
using haulpath::VariantResult;

namespace {

constexpr double kPiWritten = 3.14159265358979323846;

// 10 m east from the origin, then a quarter turn to the left of radius 10,
// which ends at (20, 10) facing north.
VariantResult handTrip() {
    Path straight;
    straight.start = Pose{0.0, 0.0, 0.0};
    straight.turning_radius_m = 10.0;
    straight.push(Steer::Straight, Gear::Forward, 10.0);
    Path arc;
    arc.start = Pose{10.0, 0.0, 0.0};
    arc.turning_radius_m = 10.0;
    arc.push(Steer::Left, Gear::Forward, 0.5 * kPiWritten * 10.0);
    VariantResult v;
    v.sections.push_back(Section{haulpath::SectionKind::Inbound, "S", straight, Gear::Forward});
    v.sections.push_back(Section{haulpath::SectionKind::Outbound, "L", arc, Gear::Forward});
    return v;
}

}  // namespace

TEST_CASE("a distance along the trip falls in its section, and past the end at the last section's end") {
    const VariantResult v = handTrip();
    const double arc_m = 0.5 * kPiWritten * 10.0;
    CHECK(v.place_at(4.0).section == 0);
    CHECK(v.place_at(4.0).along_m == doctest::Approx(4.0));
    CHECK(v.place_at(10.0).section == 0);  // a section's end is still in it
    CHECK(v.place_at(12.5).section == 1);
    CHECK(v.place_at(12.5).along_m == doctest::Approx(2.5));
    CHECK(v.place_at(500.0).section == 1);
    CHECK(v.place_at(500.0).along_m == doctest::Approx(arc_m));
    CHECK(v.section_start_m(0) == 0.0);
    CHECK(v.section_start_m(1) == doctest::Approx(10.0));
    CHECK(v.section_start_m(7) == doctest::Approx(10.0 + arc_m));  // past the last: the trip's length
    CHECK(VariantResult{}.place_at(3.0).section == -1);
}

TEST_CASE("the pose a distance along the trip is where the truck is, worked by hand") {
    const VariantResult v = handTrip();
    const Pose on_straight = v.pose_at(4.0);
    CHECK(on_straight.x_m == doctest::Approx(4.0));
    CHECK(on_straight.y_m == doctest::Approx(0.0).scale(1.0));
    // Half way round the quarter turn: 45 degrees about the centre (10, 10).
    const Pose mid_arc = v.pose_at(10.0 + 0.25 * kPiWritten * 10.0);
    CHECK(mid_arc.x_m == doctest::Approx(10.0 + 10.0 * std::sin(kPiWritten / 4.0)));
    CHECK(mid_arc.y_m == doctest::Approx(10.0 - 10.0 * std::cos(kPiWritten / 4.0)));
    CHECK(mid_arc.heading_rad == doctest::Approx(kPiWritten / 4.0));
    const Pose past_end = v.pose_at(500.0);
    CHECK(past_end.x_m == doctest::Approx(20.0));
    CHECK(past_end.y_m == doctest::Approx(10.0));
    CHECK(past_end.heading_rad == doctest::Approx(kPiWritten / 2.0));
    const Pose none = VariantResult{}.pose_at(3.0);
    CHECK(none.x_m == 0.0);
    CHECK(none.y_m == 0.0);
}
