// The exact clearance of a moving body, held to a brute force of the tests'
// own (clearance_oracle.h) with the body placed every 2 mm of path, and to
// cases worked by hand.
#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/curves/dubins.h"
#include "haulpath/site/clearance.h"
#include "clearance_oracle.h"
#include "test_support.h"
#include "sweep.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

// A star-shaped polygon: simple, and often not convex.
std::vector<Vec2> star(test::Rng& rng, Vec2 centre, double size, int n) {
    std::vector<Vec2> poly;
    for (int i = 0; i < n; ++i) {
        const double a = kTwoPi * (i + rng.uniform(0.1, 0.9)) / n, r = size * rng.uniform(0.3, 1.0);
        poly.push_back({centre.x_m + r * std::cos(a), centre.y_m + r * std::sin(a)});
    }
    return poly;
}

Path random_path(test::Rng& rng, double r) {
    const Pose from = rng.pose(40.0), to = rng.pose(40.0);
    Path path = dubins_shortest_path(from, to, r, WordSet::All);
    // Cut it short, so the brute force stays affordable, and drive some of it in reverse.
    std::vector<Segment> kept;
    double left = rng.uniform(5.0, 45.0);
    const bool reverse = rng.uniform(0.0, 1.0) < 0.3;
    for (Segment seg : path.segments) {
        if (left <= 0.0) break;
        seg.length_m = std::min(seg.length_m, left);
        left -= seg.length_m;
        if (reverse) seg.gear = Gear::Reverse;
        kept.push_back(seg);
    }
    path.segments = kept;
    return path;
}

// Random layouts: a short Dubins path, some driven in reverse; a body; a
// barrier to stay out of or a boundary to stay within.
void random_layouts(unsigned seed, int count) {
    test::Rng rng(seed);
    int touching = 0, met_between_samples = 0;
    for (int i = 0; i < count; ++i) {
        const double r = rng.uniform(8.0, 35.0);
        TruckParams truck;
        truck.body_width_m = rng.uniform(2.0, std::min(10.0, 1.9 * r));
        truck.body_length_m = rng.uniform(4.0, 16.0);
        truck.rear_overhang_m = rng.uniform(0.0, 0.5 * truck.body_length_m);
        const BodyShape body = body_shape(truck);
        const Path path = random_path(rng, r);
        const bool boundary = i % 3 == 2;
        const Vec2 centre{rng.uniform(-40, 40), rng.uniform(-40, 40)};
        const std::vector<Vec2> outline = boundary ? star(rng, path.start.position(), rng.uniform(20.0, 80.0), 5 + static_cast<int>(rng.uniform(0, 12)))
                                                   : star(rng, centre, rng.uniform(3.0, 25.0), 3 + static_cast<int>(rng.uniform(0, 9)));
        const std::vector<Barrier> barriers = {{"B", BarrierKind::Other, outline}};
        const Obstacles obstacles = boundary ? Obstacles({}, &outline) : Obstacles(barriers, nullptr);
        const PathClearance exact = path_clearance(path, body, obstacles, 0.0);
        const Brute brute = brute_clearance(path, body, outline, 0.002, boundary);
        CAPTURE(i);
        CAPTURE(boundary);
        if (brute.clearance_m == 0.0) {
            ++touching;
            CHECK(exact.closest.clearance_m == 0.0);  // never a touch missed
            // An overlap, said where it begins: never after the first sample
            // that meets it, and where the body does meet it.
            CHECK(exact.closest.overlapping);
            CHECK(exact.closest.along_m <= brute.along_m + 1e-6);
            const std::vector<Vec2> there_body =
                body_at(pose_along(path, exact.closest.along_m), body.front_m, body.rear_m, body.half_width_m);
            const double there = boundary ? static_inside_distance(there_body, outline) : static_distance(there_body, outline);
            CHECK(there <= 1e-5);
            if (exact.closest.along_m < brute.along_m - 0.002 - 1e-6) ++met_between_samples;
        } else if (exact.closest.clearance_m == 0.0) {
            CHECK(brute.clearance_m < 1e-3);  // a touch too brief for the samples, never an invented one
        } else {
            CHECK(std::fabs(exact.closest.clearance_m - brute.clearance_m) <= 1e-6);
        }
        // The place it names is as near as it says.
        if (exact.closest.clearance_m > 0.0 && exact.closest.clearance_m < INFINITY) {
            const std::vector<Vec2> there_body =
                body_at(pose_along(path, exact.closest.along_m), body.front_m, body.rear_m, body.half_width_m);
            const double there = boundary ? static_inside_distance(there_body, outline) : static_distance(there_body, outline);
            CHECK(std::fabs(there - exact.closest.clearance_m) <= 1e-6);
        }
    }
    CHECK(touching > count / 10);  // the layouts include plenty of collisions
    CHECK(met_between_samples <= touching / 50);  // touches too brief for the samples are rare
    CHECK(touching < count * 9 / 10);
}

}  // namespace

TEST_CASE("exact clearance against the brute force: random layouts, part 1 of 4" * kSweep) { random_layouts(12, 500); }
TEST_CASE("exact clearance against the brute force: random layouts, part 2 of 4" * kSweep) { random_layouts(13, 500); }
TEST_CASE("exact clearance against the brute force: random layouts, part 3 of 4" * kSweep) { random_layouts(14, 500); }
TEST_CASE("exact clearance against the brute force: random layouts, part 4 of 4" * kSweep) { random_layouts(15, 500); }

namespace {

// A body 4 m wide, 10 m long, the rear axle 2 m from the rear.
TruckParams small_truck() {
    TruckParams t;
    t.body_width_m = 4.0;
    t.body_length_m = 10.0;
    t.rear_overhang_m = 2.0;
    return t;
}

Path one_segment(Pose start, Steer steer, Gear gear, double length_m, double r) {
    Path path;
    path.start = start;
    path.turning_radius_m = r;
    path.push(steer, gear, length_m);
    return path;
}

}  // namespace

TEST_CASE("a barrier swallowed whole by the body, though no corner of the body enters it") {
    // A small triangle in the lane, narrower than the body: the front edge
    // meets its base 7 m on, when the front (8 m ahead of the axle) reaches x = 15.
    const std::vector<Barrier> barriers = {{"Rock", BarrierKind::Other, {{15, -1}, {25, 0}, {15, 1}}}};
    const PathClearance c = path_clearance(one_segment({0, 0, 0}, Steer::Straight, Gear::Forward, 20.0, 28.4),
                                           body_shape(small_truck()), Obstacles(barriers, nullptr), 1.0);
    CHECK(c.closest.clearance_m == 0.0);
    CHECK(c.closest.obstacle == 0);
    CHECK(c.closest.along_m == doctest::Approx(7.0));
    REQUIRE(c.conflicts.size() == 1);
    CHECK(c.conflicts[0].overlapping);
}

TEST_CASE("a body that drives into a barrier part-way along a segment overlaps it from where it enters") {
    // The front, 8 m ahead of the axle, reaches the box's west face at x = 30
    // after 22 m; the body then drives on through it.
    const std::vector<Barrier> barriers = {{"Box", BarrierKind::Other, {{30, -1}, {34, -1}, {34, 1}, {30, 1}}}};
    for (double length_m : {25.0, 40.0, 60.0}) {
        CAPTURE(length_m);
        const PathClearance c = path_clearance(one_segment({0, 0, 0}, Steer::Straight, Gear::Forward, length_m, 28.4),
                                               body_shape(small_truck()), Obstacles(barriers, nullptr), 1.0);
        REQUIRE(c.conflicts.size() == 1);
        CHECK(c.conflicts[0].overlapping);
        CHECK(c.conflicts[0].clearance_m == 0.0);
        CHECK(c.conflicts[0].along_m == doctest::Approx(22.0).epsilon(1e-7));
    }
    // Reversing on an arc into it: the first meeting the brute force sees.
    const Path arc = one_segment({20, 0, 0}, Steer::Left, Gear::Reverse, 30.0, 20.0);
    const std::vector<Vec2> box = {{-2, 2}, {6, 2}, {6, 9}, {-2, 9}};
    const std::vector<Barrier> under = {{"Box", BarrierKind::Other, box}};
    const BodyShape shape = body_shape(small_truck());
    const PathClearance c = path_clearance(arc, shape, Obstacles(under, nullptr), 0.5);
    const Brute brute = brute_clearance(arc, shape, box, 0.001);
    REQUIRE(brute.clearance_m == 0.0);
    REQUIRE(c.conflicts.size() == 1);
    CHECK(c.conflicts[0].overlapping);
    CHECK(c.conflicts[0].along_m <= brute.along_m + 1e-9);
    CHECK(c.conflicts[0].along_m >= brute.along_m - 0.001 - 1e-9);
}

TEST_CASE("a body on an arc grazing a barrier's vertex with its outer front corner") {
    // A left arc of radius 20 about (0, 20), a quarter turn. The front right
    // corner (8 m ahead, 2 m right) runs at sqrt(8^2 + 22^2) from the centre,
    // farther than any other point of the body; the vertex lies 0.3 m beyond.
    const double reach = std::sqrt(8.0 * 8.0 + 22.0 * 22.0);
    const Vec2 centre{0.0, 20.0};
    const auto polar = [&](double radius, double deg) {
        return Vec2{centre.x_m + radius * std::cos(rad_from_deg(deg)), centre.y_m + radius * std::sin(rad_from_deg(deg))};
    };
    const std::vector<Barrier> barriers = {
        {"Post", BarrierKind::Building, {polar(reach + 0.3, -25.0), polar(reach + 5.0, -22.0), polar(reach + 5.0, -28.0)}}};
    const PathClearance c = path_clearance(one_segment({0, 0, 0}, Steer::Left, Gear::Forward, 20.0 * kHalfPi, 20.0),
                                           body_shape(small_truck()), Obstacles(barriers, nullptr), 1.0);
    CHECK(c.closest.clearance_m == doctest::Approx(0.3).epsilon(1e-12));
    CHECK(c.closest.obstacle_point.x_m == doctest::Approx(polar(reach + 0.3, -25.0).x_m));
    // The corner started at -70.0 degrees about the centre and reaches -25 after 45 degrees of the turn.
    const double start_deg = deg_from_rad(std::atan2(-22.0, 8.0));
    CHECK(c.closest.along_m == doctest::Approx(20.0 * rad_from_deg(-25.0 - start_deg)));
    REQUIRE(c.conflicts.size() == 1);  // nearer than the 1 m margin
}

TEST_CASE("reversing on an arc swings the rear overhang out across a barrier") {
    // Facing east at the origin, reversing on a left arc of radius 20 (the
    // centre to the left, at (0, 20)): the truck turns clockwise and its rear
    // right corner, 2 m behind and 2 m right of the axle, swings out to
    // sqrt(2^2 + 22^2) from the centre, beyond the body's side at 22.
    TruckParams t = small_truck();
    const Vec2 centre{0.0, 20.0};
    const auto polar = [&](double radius, double deg) {
        return Vec2{centre.x_m + radius * std::cos(rad_from_deg(deg)), centre.y_m + radius * std::sin(rad_from_deg(deg))};
    };
    const Path path = one_segment({0, 0, 0}, Steer::Left, Gear::Reverse, 10.0, 20.0);
    const double rear_reach = std::sqrt(2.0 * 2.0 + 22.0 * 22.0);
    // At -122 degrees only the overhang behind the axle reaches: the side ahead
    // of it, which runs farther out, trails and stops short of there.
    for (const auto& [radius, expected] : {std::pair{22.05, 0.0}, std::pair{rear_reach + 0.05, 0.05}}) {
        CAPTURE(radius);
        const std::vector<Barrier> barriers = {
            {"Berm", BarrierKind::Berm, {polar(radius, -122.0), polar(radius + 6.0, -119.0), polar(radius + 6.0, -125.0)}}};
        const PathClearance c = path_clearance(path, body_shape(t), Obstacles(barriers, nullptr), 1.0);
        CHECK(c.closest.clearance_m == doctest::Approx(expected).epsilon(1e-9).scale(1.0));
    }
    // Driven forward instead, the same arc turns the other way and stays clear.
    const std::vector<Barrier> barriers = {
        {"Berm", BarrierKind::Berm, {polar(22.1, -110.0), polar(28.1, -107.0), polar(28.1, -113.0)}}};
    CHECK(path_clearance(one_segment({0, 0, 0}, Steer::Left, Gear::Forward, 10.0, 20.0), body_shape(t),
                         Obstacles(barriers, nullptr), 1.0)
              .closest.clearance_m > 1.0);
}

TEST_CASE("a path exactly at the margin from a barrier is clear; a hair nearer is a conflict") {
    const Path path = one_segment({0, 0, 0}, Steer::Straight, Gear::Forward, 30.0, 28.4);
    const auto wall_at = [](double y) {
        return std::vector<Barrier>{{"Wall", BarrierKind::Building, {{5, y}, {25, y}, {25, y + 3}, {5, y + 3}}}};
    };
    const std::vector<Barrier> at_margin = wall_at(2.0 + 1.0);
    const PathClearance c = path_clearance(path, body_shape(small_truck()), Obstacles(at_margin, nullptr), 1.0);
    CHECK(c.closest.clearance_m == 1.0);
    CHECK(c.conflicts.empty());
    const std::vector<Barrier> nearer = wall_at(2.0 + 1.0 - 1e-9);
    CHECK(path_clearance(path, body_shape(small_truck()), Obstacles(nearer, nullptr), 1.0).conflicts.size() == 1);
}

TEST_CASE("the boundary: the body must stay within it") {
    const std::vector<Vec2> pad{{-10, -10}, {40, -10}, {40, 10}, {-10, 10}};
    const PathClearance inside = path_clearance(one_segment({0, 0, 0}, Steer::Straight, Gear::Forward, 20.0, 28.4),
                                                body_shape(small_truck()), Obstacles({}, &pad), 1.0);
    // The front reaches x = 28 of 40; the sides stay 8 m from the edges.
    CHECK(inside.closest.clearance_m == doctest::Approx(8.0));
    CHECK(inside.closest.obstacle == kBoundary);
    const PathClearance leaving = path_clearance(one_segment({0, 0, 0}, Steer::Straight, Gear::Forward, 40.0, 28.4),
                                                 body_shape(small_truck()), Obstacles({}, &pad), 1.0);
    CHECK(leaving.closest.clearance_m == 0.0);
    CHECK(leaving.closest.along_m == doctest::Approx(32.0));  // the front at x = 40
    CHECK(leaving.closest.overlapping);
}
