#include "haulpath/curves/point_approach.h"

#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

Vec2 circle_centre(const Pose& p, Steer side, double r) {
    return p.position() + ((side == Steer::Left ? 1.0 : -1.0) * r) * perp(direction(p.heading_rad));
}

// Brute force: scan the arc's turn for the points at which the target lies dead
// ahead; the shortest such arc plus the straight.
std::optional<double> brute_arc_line_m(const Pose& from, Vec2 target, double r, Steer side) {
    auto ahead = [&](double t) {
        const Pose p = drive(from, side, std::fmax(t, 0.0) * r, r);
        return cross(direction(p.heading_rad), target - p.position());
    };
    std::optional<double> best;
    for (double t : scan_roots(ahead, -1e-3, kTwoPi, 7200)) {
        t = std::fmax(t, 0.0);
        const Pose p = drive(from, side, t * r, r);
        const double s = dot(direction(p.heading_rad), target - p.position());
        if (s < 0.0) continue;
        if (!best || t * r + s < *best) best = t * r + s;
    }
    return best;
}

}  // namespace

TEST_CASE("arc and line reach the point and arrive along the line") {
    Rng rng(41);
    const double r = 28.4;
    int outside = 0;
    for (int i = 0; i < 3000; ++i) {
        const Pose a = rng.pose(150.0);
        const Vec2 target = rng.pose(150.0).position();
        for (Steer side : {Steer::Left, Steer::Right}) {
            const std::optional<Path> path = arc_line_to_point(a, target, r, side);
            const bool inside = norm(target - circle_centre(a, side, r)) < r;
            REQUIRE(path.has_value() == !inside);
            if (!path) continue;
            ++outside;
            CHECK(position_error_m(path->end_pose(), {target.x_m, target.y_m, 0.0}) < kPoseTolM);
            CHECK(path->length_m() >= norm(target - a.position()) - 1e-9);
            const std::optional<double> brute = brute_arc_line_m(a, target, r, side);
            REQUIRE(brute.has_value());
            CHECK(std::fabs(path->length_m() - *brute) < 1e-6);
        }
    }
    CHECK(outside > 5000);
}

TEST_CASE("a point straight ahead is a straight; a point inside the circle needs two arcs") {
    const double r = 20.0;
    const Pose a{0.0, 0.0, 0.0};
    const std::optional<Path> ahead = arc_line_to_point(a, {50.0, 0.0}, r, Steer::Left);
    REQUIRE(ahead.has_value());
    CHECK(ahead->form() == "S");
    CHECK(ahead->length_m() == doctest::Approx(50.0));

    // (5, 10) lies inside the left circle (centre (0, 20)): no LS, but RL reaches it.
    CHECK_FALSE(arc_line_to_point(a, {5.0, 10.0}, r, Steer::Left).has_value());
    CHECK_FALSE(arc_arc_to_point(a, {5.0, 10.0}, r, Steer::Left).has_value());
    const std::optional<Path> rl = arc_arc_to_point(a, {5.0, 10.0}, r, Steer::Right);
    REQUIRE(rl.has_value());
    CHECK(rl->form() == "RL");
    CHECK(position_error_m(rl->end_pose(), {5.0, 10.0, 0.0}) < kPoseTolM);
}

TEST_CASE("arc-arc paths reach their point whenever they exist") {
    Rng rng(42);
    const double r = 28.4;
    int found = 0;
    for (int i = 0; i < 3000; ++i) {
        const Pose a = rng.pose(80.0);
        const Vec2 target{a.x_m + rng.uniform(-2.5 * r, 2.5 * r), a.y_m + rng.uniform(-2.5 * r, 2.5 * r)};
        for (Steer first : {Steer::Left, Steer::Right}) {
            const std::optional<Path> path = arc_arc_to_point(a, target, r, first);
            const double d = norm(target - circle_centre(a, first, r));
            CHECK(path.has_value() == (d >= r && d <= 3.0 * r));
            if (!path) continue;
            ++found;
            CHECK(position_error_m(path->end_pose(), {target.x_m, target.y_m, 0.0}) < kPoseTolM);
            for (const Segment& seg : path->segments) CHECK(seg.steer != Steer::Straight);
        }
    }
    CHECK(found > 2000);
}
