// Exact distances between points, segments and arcs, held to dense sampling
// with a point-to-segment distance of the test's own, and to cases by hand.
#include <algorithm>
#include <cmath>

#include "haulpath/geom/distance.h"
#include "haulpath/geom/polygon.h"
#include "test_support.h"

using namespace haulpath;

namespace {

// Point to segment, worked here: the foot of the perpendicular, clamped.
double ref_point_segment(Vec2 p, Vec2 a, Vec2 b) {
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    const double len2 = dx * dx + dy * dy;
    double u = len2 > 0 ? ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2 : 0.0;
    u = std::max(0.0, std::min(1.0, u));
    return std::hypot(p.x_m - (a.x_m + u * dx), p.y_m - (a.y_m + u * dy));
}

// The arc sampled every `n`th of its sweep, each sample against the segment.
double sampled_arc_segment(const Arc& arc, Vec2 b0, Vec2 b1, int n) {
    double best = INFINITY;
    for (int i = 0; i <= n; ++i) {
        const double angle = arc.start_rad + arc.sweep_rad * i / n;
        const Vec2 p{arc.centre.x_m + arc.radius_m * std::cos(angle), arc.centre.y_m + arc.radius_m * std::sin(angle)};
        best = std::min(best, ref_point_segment(p, b0, b1));
    }
    return best;
}

Vec2 v(test::Rng& rng, double half) { return {rng.uniform(-half, half), rng.uniform(-half, half)}; }

}  // namespace

TEST_CASE("arc to segment: never above dense sampling, never below it by more than a sample step") {
    test::Rng rng(3);
    const int n = 20000;
    for (int i = 0; i < 4000; ++i) {
        Arc arc{v(rng, 30.0), rng.uniform(0.0, 40.0), rng.uniform(-4.0, 4.0), rng.uniform(-7.0, 7.0)};
        if (i % 10 == 0) arc.sweep_rad = 0.0;
        const Vec2 b0 = v(rng, 60.0), b1 = i % 7 == 0 ? b0 : v(rng, 60.0);
        const Closest exact = arc_segment(arc, b0, b1);
        const double sampled = sampled_arc_segment(arc, b0, b1, n);
        CAPTURE(i);
        CHECK(exact.distance_m <= sampled + 1e-9);
        CHECK(exact.distance_m >= sampled - arc.radius_m * std::fabs(arc.sweep_rad) / n - 1e-9);
        // The distance is reached where it says.
        CHECK(exact.t >= 0.0);
        CHECK(exact.t <= 1.0);
        CHECK(ref_point_segment(arc.at(exact.t), b0, b1) == doctest::Approx(exact.distance_m).epsilon(1e-9).scale(1.0));
    }
}

TEST_CASE("arc to segment by hand: tangent, crossing, the near side out of the arc's reach") {
    // A quarter circle of radius 10 about the origin, from east to north.
    const Arc quarter{{0.0, 0.0}, 10.0, 0.0, kHalfPi};
    // A horizontal segment at y = 12 above it: the top of the arc, 2 away.
    Closest c = arc_segment(quarter, {-5.0, 12.0}, {5.0, 12.0});
    CHECK(c.distance_m == doctest::Approx(2.0));
    CHECK(c.t == doctest::Approx(1.0));
    // The same line tangent: touching.
    CHECK(arc_segment(quarter, {-5.0, 10.0}, {5.0, 10.0}).distance_m == doctest::Approx(0.0).scale(1.0));
    // Crossing the arc at 45 degrees.
    c = arc_segment(quarter, {0.0, 0.0}, {20.0, 20.0});
    CHECK(c.distance_m == 0.0);
    CHECK(c.t == doctest::Approx(0.5));
    // A segment below the x axis, square under the arc's start: the circle
    // comes nearest at the bottom, which the quarter does not reach, so the
    // arc's start (10, 0) is nearest, 13 m from the segment's end (5, -12).
    c = arc_segment(quarter, {-5.0, -12.0}, {5.0, -12.0});
    CHECK(c.distance_m == doctest::Approx(13.0).epsilon(1e-12));
    CHECK(c.t == doctest::Approx(0.0).scale(1.0));
    CHECK(c.distance_m == doctest::Approx(ref_point_segment({10.0, 0.0}, {-5.0, -12.0}, {5.0, -12.0})));
    // Clockwise sweep: from north back to east.
    const Arc back{{0.0, 0.0}, 10.0, kHalfPi, -kHalfPi};
    c = arc_segment(back, {-5.0, 12.0}, {5.0, 12.0});
    CHECK(c.distance_m == doctest::Approx(2.0));
    CHECK(c.t == doctest::Approx(0.0));
}

TEST_CASE("segment to segment and point to segment, against sampling") {
    test::Rng rng(4);
    for (int i = 0; i < 3000; ++i) {
        const Vec2 a0 = v(rng, 50.0), a1 = v(rng, 50.0), b0 = v(rng, 50.0), b1 = v(rng, 50.0);
        const Closest exact = segment_segment(a0, a1, b0, b1);
        double sampled = INFINITY;
        for (int k = 0; k <= 5000; ++k) sampled = std::min(sampled, ref_point_segment(a0 + (k / 5000.0) * (a1 - a0), b0, b1));
        CAPTURE(i);
        CHECK(exact.distance_m <= sampled + 1e-9);
        CHECK(exact.distance_m >= sampled - norm(a1 - a0) / 5000.0 - 1e-9);
        CHECK(ref_point_segment(a0 + exact.t * (a1 - a0), b0, b1) == doctest::Approx(exact.distance_m).scale(1.0));
    }
    CHECK(segments_meet({0, 0}, {2, 2}, {0, 2}, {2, 0}));
    CHECK(segments_meet({0, 0}, {2, 0}, {2, 0}, {3, 5}));  // touching at an end
    CHECK_FALSE(segments_meet({0, 0}, {1, 0}, {2, 0}, {3, 0}));
    CHECK(segments_meet({0, 0}, {2, 0}, {1, 0}, {3, 0}));  // overlapping on one line
}

TEST_CASE("polygons: what is well formed, inside, overlapping") {
    const Polygon square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    CHECK_FALSE(polygon_problem(square).has_value());
    CHECK(*polygon_problem({{0, 0}, {1, 0}}) == "fewer than 3 vertices (2)");
    CHECK(*polygon_problem({{0, 0}, {1, 0}, {1, 1}, {1, 0}}) == "vertices 1 and 3 are the same point");
    CHECK(*polygon_problem({{0, 0}, {10, 0}, {0, 10}, {10, 10}}) == "edges 1-2 and 3-0 cross");
    CHECK(*polygon_problem({{0, 0}, {10, 0}, {5, 0}}) == "the outline turns back on itself at vertex 1");
    CHECK(point_in_polygon({5, 5}, square));
    CHECK(point_in_polygon({10, 5}, square));  // on the edge
    CHECK_FALSE(point_in_polygon({11, 5}, square));
    // A plus sign: neither holds a corner of the other, yet they overlap.
    const Polygon wide{{-5, 4}, {15, 4}, {15, 6}, {-5, 6}};
    CHECK(polygons_overlap(square, wide));
    CHECK(polygons_overlap(square, {{2, 2}, {3, 2}, {3, 3}}));  // one inside the other
    CHECK_FALSE(polygons_overlap(square, {{20, 20}, {30, 20}, {30, 30}}));
    CHECK(twice_signed_area(square) == 200.0);
    CHECK(box_distance(bounding_box(square), bounding_box(Polygon{{13, 14}, {20, 14}, {20, 20}})) == doctest::Approx(5.0));
}
