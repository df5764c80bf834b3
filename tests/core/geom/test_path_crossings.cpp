// Where two paths meet, against brute force: both paths driven densely with
// `advance` alone (Path::sample, pose_at), their polylines crossed chord by
// chord, and every meeting's point and angle re-worked from the poses the
// paths actually reach there.
#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/curves/dubins.h"
#include "haulpath/geom/path_crossings.h"
#include "crossing_oracle.h"
#include "test_support.h"
#include "sweep.h"

using namespace haulpath;
using haulpath::test::brute_crossings;
using haulpath::test::BruteCrossing;

namespace {

constexpr double kR = 28.4;

Path straight(Pose from, double length_m) {
    Path p{from, kR, {}};
    p.push(Steer::Straight, Gear::Forward, length_m);
    return p;
}

// Every meeting lies on both paths where it says, at the angle their poses
// there make.
void check_meetings_on_paths(const Path& a, const Path& b, const PathCrossings& found) {
    for (const PathMeeting& m : found.meetings) {
        const Pose pa = a.pose_at(m.along_a_m), pb = b.pose_at(m.along_b_m);
        CHECK(std::hypot(pa.x_m - m.at.x_m, pa.y_m - m.at.y_m) < 1e-6);
        CHECK(std::hypot(pb.x_m - m.at.x_m, pb.y_m - m.at.y_m) < 1e-6);
        if (!m.touching) CHECK(std::fabs(m.angle_deg - test::line_angle_deg(pa.heading_rad, pb.heading_rad)) < 0.01);
    }
}

}  // namespace

TEST_CASE("two straights crossing square, and at 30 degrees, where and how a hand works it") {
    const Path a = straight({0.0, 0.0, 0.0}, 100.0);               // east along y = 0
    const Path b = straight({40.0, -50.0, kHalfPi}, 100.0);        // north along x = 40
    const PathCrossings square = path_crossings(a, b);
    REQUIRE(square.meetings.size() == 1);
    CHECK(square.meetings[0].at.x_m == doctest::Approx(40.0));
    CHECK(square.meetings[0].at.y_m == doctest::Approx(0.0).scale(1.0));
    CHECK(square.meetings[0].along_a_m == doctest::Approx(40.0));
    CHECK(square.meetings[0].along_b_m == doctest::Approx(50.0));
    CHECK(square.meetings[0].angle_deg == doctest::Approx(90.0));
    CHECK_FALSE(square.meetings[0].touching);
    CHECK(square.overlaps.empty());

    // From (10, -10) at 30 degrees: it meets y = 0 after 20 m, at x = 10 + 20 cos 30.
    const Path c = straight({10.0, -10.0, kPi / 6.0}, 60.0);
    const PathCrossings slant = path_crossings(a, c);
    REQUIRE(slant.meetings.size() == 1);
    CHECK(slant.meetings[0].at.x_m == doctest::Approx(10.0 + 20.0 * std::sqrt(3.0) / 2.0));
    CHECK(slant.meetings[0].along_b_m == doctest::Approx(20.0));
    CHECK(slant.meetings[0].angle_deg == doctest::Approx(30.0));
    // Short of the line: no meeting.
    CHECK(path_crossings(a, straight({10.0, -10.0, kPi / 6.0}, 19.0)).meetings.empty());
}

TEST_CASE("a straight along a circle's edge touches it; a straight along another shares a stretch") {
    // A left arc from the origin heading east: its circle's centre is (0, kR).
    Path arc{{0.0, 0.0, 0.0}, kR, {}};
    arc.push(Steer::Left, Gear::Forward, kR * kHalfPi);
    // A straight along the circle's tangent y = 0 touches it at the origin,
    // where the arc starts.
    const PathCrossings touch = path_crossings(straight({-30.0, 0.0, 0.0}, 60.0), arc);
    REQUIRE(touch.meetings.size() == 1);
    CHECK(touch.meetings[0].touching);
    CHECK(touch.meetings[0].angle_deg == 0.0);
    CHECK(touch.meetings[0].along_a_m == doctest::Approx(30.0));
    CHECK(touch.meetings[0].along_b_m == doctest::Approx(0.0).scale(1.0));

    // Two straights on one line, overlapping from x = 20 to x = 50.
    const PathCrossings shared = path_crossings(straight({0.0, 5.0, 0.0}, 50.0), straight({70.0, 5.0, kPi}, 50.0));
    CHECK(shared.meetings.empty());
    REQUIRE(shared.overlaps.size() == 1);
    CHECK(shared.overlaps[0].from_a_m == doctest::Approx(20.0));
    CHECK(shared.overlaps[0].to_a_m == doctest::Approx(50.0));
    CHECK(shared.overlaps[0].length_m() == doctest::Approx(30.0));
    // The second runs the other way: its stretch goes from 50 m back to 20 m along it.
    CHECK(shared.overlaps[0].from_b_m == doctest::Approx(50.0));
    CHECK(shared.overlaps[0].to_b_m == doctest::Approx(20.0));
    // End to end on one line: a touch, no stretch.
    const PathCrossings ends = path_crossings(straight({0.0, 5.0, 0.0}, 50.0), straight({50.0, 5.0, 0.0}, 10.0));
    CHECK(ends.overlaps.empty());
    REQUIRE(ends.meetings.size() == 1);
    CHECK(ends.meetings[0].touching);
}

TEST_CASE("arcs on one circle share the stretch their turns have in common") {
    Path a{{0.0, 0.0, 0.0}, kR, {}};
    a.push(Steer::Left, Gear::Forward, kR * kHalfPi);  // a quarter turn about (0, kR)
    // From 45 degrees round the same circle, a quarter turn more.
    const Pose mid = a.pose_at(kR * kPi / 4.0);
    Path b{mid, kR, {}};
    b.push(Steer::Left, Gear::Forward, kR * kHalfPi);
    const PathCrossings shared = path_crossings(a, b);
    REQUIRE(shared.overlaps.size() == 1);
    CHECK(shared.overlaps[0].from_a_m == doctest::Approx(kR * kPi / 4.0));
    CHECK(shared.overlaps[0].to_a_m == doctest::Approx(kR * kHalfPi));
    CHECK(shared.overlaps[0].from_b_m == doctest::Approx(0.0).scale(1.0));
    CHECK(shared.overlaps[0].to_b_m == doctest::Approx(kR * kPi / 4.0));
    CHECK(shared.meetings.empty());
    // The same circle driven the other way round (reversing on the right arc).
    Path back{a.end_pose(), kR, {}};
    back.push(Steer::Left, Gear::Reverse, kR * kHalfPi);
    const PathCrossings reversed = path_crossings(a, back);
    REQUIRE(reversed.overlaps.size() == 1);
    CHECK(reversed.overlaps[0].length_m() == doctest::Approx(kR * kHalfPi));
}

TEST_CASE("a crossing at the joint of two pieces is one meeting") {
    // A path whose straight ends, and arc begins, exactly on the other's line.
    Path a{{0.0, -20.0, kHalfPi}, kR, {}};
    a.push(Steer::Straight, Gear::Forward, 20.0);
    a.push(Steer::Right, Gear::Forward, 10.0);
    const PathCrossings found = path_crossings(a, straight({-50.0, 0.0, 0.0}, 100.0));
    REQUIRE(found.meetings.size() == 1);
    CHECK(found.meetings[0].along_a_m == doctest::Approx(20.0));
    CHECK(found.meetings[0].angle_deg == doctest::Approx(90.0));
}

TEST_CASE("random Dubins paths: every crossing the dense polylines show is found, and none invented" * kSweep) {
    test::Rng rng(20261222);
    int crossings = 0, compared = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        CAPTURE(trial);
        // Paths of one and of two legs (through a waypoint), in a 160 m square.
        const auto path = [&](bool two_legs) {
            const Pose from = rng.pose(80.0), via = rng.pose(80.0);
            Path p = dubins_shortest_path(from, via, kR, WordSet::All);
            if (two_legs) p.append(dubins_shortest_path(via, rng.pose(80.0), kR, WordSet::All));
            return p;
        };
        const Path a = path(trial % 2 == 0);
        Path b = path(trial % 4 < 2);
        // Some in reverse gear: the trace is the same shape, driven backwards.
        if (trial % 3 == 0)
            for (Segment& s : b.segments) s.gear = Gear::Reverse;
        const PathCrossings found = path_crossings(a, b);
        check_meetings_on_paths(a, b, found);
        REQUIRE(found.overlaps.empty());  // random paths share no stretch
        constexpr double kStepM = 0.05;
        const std::vector<BruteCrossing> brute = brute_crossings(a, b, kStepM);
        // Every polyline crossing is near a meeting found...
        for (const BruteCrossing& c : brute) {
            const bool near = std::any_of(found.meetings.begin(), found.meetings.end(), [&](const PathMeeting& m) {
                return std::hypot(m.at.x_m - c.at.x_m, m.at.y_m - c.at.y_m) < 0.05;
            });
            CHECK(near);
            ++compared;
        }
        // ...and every crossing found, not a touch, and not too shallow for
        // chords 5 cm long to show, is where the polylines cross.
        for (const PathMeeting& m : found.meetings) {
            if (m.touching || m.angle_deg < 1.0) continue;
            ++crossings;
            const bool near = std::any_of(brute.begin(), brute.end(), [&](const BruteCrossing& c) {
                return std::hypot(m.at.x_m - c.at.x_m, m.at.y_m - c.at.y_m) < 0.05;
            });
            CHECK(near);
        }
    }
    MESSAGE(crossings << " crossings found, " << compared << " polyline crossings compared");
    CHECK(crossings > 1000);
}
