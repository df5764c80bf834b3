#include "haulpath/approach/turntable_entry.h"

#include "haulpath/curves/point_approach.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

TEST_CASE("the allowed 180 degrees face the crusher, the reverse of the exit bearing") {
    const double exit_rad = heading_from_bearing_rad(180.0);  // leaves southwards
    CHECK(entry_heading_allowed(heading_from_bearing_rad(0.0), exit_rad));   // straight at the crusher
    CHECK(entry_heading_allowed(heading_from_bearing_rad(60.0), exit_rad));
    CHECK(entry_heading_allowed(heading_from_bearing_rad(90.0), exit_rad));  // boundary: at right angles
    CHECK(entry_heading_allowed(heading_from_bearing_rad(270.0), exit_rad));
    CHECK_FALSE(entry_heading_allowed(heading_from_bearing_rad(91.0), exit_rad));
    CHECK_FALSE(entry_heading_allowed(heading_from_bearing_rad(180.0), exit_rad));
    CHECK(turntable_rotation_rad(heading_from_bearing_rad(0.0), exit_rad) == doctest::Approx(kPi));
    CHECK(turntable_rotation_rad(heading_from_bearing_rad(90.0), exit_rad) == doctest::Approx(kHalfPi));
    CHECK(turntable_rotation_rad(heading_from_bearing_rad(300.0), exit_rad) == doctest::Approx(rad_from_deg(120.0)));
}

TEST_CASE("a front dump is entered directly (the paper's Figure 2, left)") {
    // Crusher to the north of the dump; the truck leaves southwards. Coming up
    // from the south-west it takes the arc and line straight onto the turntable.
    const Pose dump{0.0, 0.0, heading_from_bearing_rad(180.0)};
    const Pose from{-150.0, -200.0, heading_from_bearing_rad(30.0)};
    const TurntableEntry e = turntable_entry_paper(from, dump, 28.4, WordSet::All);
    CHECK(e.rule_case == "direct");
    CHECK(e.path.segments.size() == 2);
    CHECK(e.path.segments.back().steer == Steer::Straight);
    CHECK(position_error_m(e.path.end_pose(), dump) < kPoseTolM);
    CHECK(entry_heading_allowed(e.arrival_heading_rad, dump.heading_rad));
    const std::optional<Path> ls = arc_line_to_point(from, dump.position(), 28.4, Steer::Left);
    const std::optional<Path> rs = arc_line_to_point(from, dump.position(), 28.4, Steer::Right);
    CHECK(e.path.length_m() == doctest::Approx(std::min(ls->length_m(), rs->length_m())));
}

TEST_CASE("a rear dump is entered at right angles when the direct entry is out of range (Figure 2, right)") {
    // Crusher to the south of the dump; the truck leaves northwards. Coming from
    // the south, any direct entry would head north: outside the allowed range.
    const double r = 28.4;
    const Pose dump{0.0, 40.0, heading_from_bearing_rad(0.0)};
    const Pose from{-20.0, -200.0, heading_from_bearing_rad(0.0)};
    for (Steer side : {Steer::Left, Steer::Right}) {
        const std::optional<Path> direct = arc_line_to_point(from, dump.position(), r, side);
        if (direct) CHECK_FALSE(entry_heading_allowed(direct->end_pose().heading_rad, dump.heading_rad));
    }
    const TurntableEntry e = turntable_entry_paper(from, dump, r, WordSet::All);
    CHECK(e.rule_case == "right-angle");
    CHECK(std::fabs(wrap_pi(e.arrival_heading_rad - dump.heading_rad)) == doctest::Approx(kHalfPi));
    CHECK(e.rotation_rad == doctest::Approx(kHalfPi));
    CHECK_POSE_REACHED(e.path.end_pose(), (Pose{dump.x_m, dump.y_m, e.arrival_heading_rad}));
    const double west = dubins_shortest_length_m(from, {dump.x_m, dump.y_m, heading_from_bearing_rad(270.0)}, r, WordSet::All);
    const double east = dubins_shortest_length_m(from, {dump.x_m, dump.y_m, heading_from_bearing_rad(90.0)}, r, WordSet::All);
    CHECK(e.path.length_m() == doctest::Approx(std::min(west, east)));
}

TEST_CASE("every turntable entry reaches the dump within the allowed range") {
    Rng rng(51);
    for (int i = 0; i < 5000; ++i) {
        const Pose from = rng.pose(150.0), dump = rng.pose(150.0);
        for (WordSet set : {WordSet::All, WordSet::Paper}) {
            const TurntableEntry e = turntable_entry_paper(from, dump, 28.4, set);
            CHECK(position_error_m(e.path.end_pose(), dump) < kPoseTolM);
            CHECK(heading_error_rad(e.path.end_pose(), {0, 0, e.arrival_heading_rad}) < kHeadingTolRad);
            CHECK(entry_heading_allowed(e.arrival_heading_rad, dump.heading_rad));
            CHECK(e.rotation_rad >= kHalfPi - 1e-9);
            CHECK(e.rotation_rad <= kPi + 1e-9);
        }
    }
}
