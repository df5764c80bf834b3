// The swept envelope held to a brute force of the test's own
// (envelope_oracle.h): the body placed every centimetre of path must lie
// inside it, and every vertex of it must lie within the tolerance of a placed
// body; and to areas worked by hand.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "envelope_oracle.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/envelopes.h"
#include "haulpath/scene/solve.h"
#include "haulpath/site/envelope.h"
#include "test_support.h"
#include "sweep.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

// Table 1's truck as the clearance sees it (body.h): 12.9 m long, 3 m of it
// behind the rear axle, 7.6 m wide.
const BodyShape kTruck{9.9, 3.0, 3.8};
constexpr double kRadiusM = 28.4;

OracleBody oracle_body(const BodyShape& b) { return {b.front_m, b.rear_m, b.half_width_m}; }

std::vector<std::vector<Vec2>> outlines_of(const Envelope& e) {
    return std::vector<std::vector<Vec2>>(e.outlines.begin(), e.outlines.end());
}

// The oracle's two promises: the true region inside, nothing beyond the tolerance.
void check_against_oracle(const Envelope& envelope, const std::vector<const Path*>& paths, const BodyShape& body,
                          double tolerance_m) {
    REQUIRE(envelope.ok);
    REQUIRE(!envelope.outlines.empty());
    CHECK(envelope.excess_m <= tolerance_m);
    const OracleBody b = oracle_body(body);
    std::vector<Placement> places;
    for (const Path* path : paths) {
        const std::vector<Placement> more = placements(*path, 0.01);
        places.insert(places.end(), more.begin(), more.end());
    }
    std::vector<Pose> poses;
    poses.reserve(places.size());
    for (const Placement& p : places) poses.push_back(p.pose());

    const EvenOddRegion region(outlines_of(envelope));
    long outside = 0, checked = 0;
    Vec2 first_outside;
    for (const Pose& pose : poses) {
        for (const Vec2 p : body_samples(pose, b)) {
            ++checked;
            if (!region.inside(p)) {
                if (outside == 0) first_outside = p;
                ++outside;
            }
        }
    }
    CAPTURE(first_outside.x_m);
    CAPTURE(first_outside.y_m);
    CHECK(checked > 0);
    CHECK(outside == 0);

    double worst_m = 0.0;
    for (const Polygon& outline : envelope.outlines)
        for (const Vec2 v : outline) worst_m = std::max(worst_m, distance_to_sweep(v, places, poses, b));
    CHECK(worst_m <= tolerance_m + 1e-6);
}

void check_path(const Path& path, const BodyShape& body = kTruck, double tolerance_m = kEnvelopeToleranceM) {
    const Envelope e = swept_envelope(path, body, tolerance_m);
    check_against_oracle(e, {&path}, body, tolerance_m);
}

Path one_segment(const Pose& start, Steer steer, Gear gear, double length_m) {
    Path path{start, kRadiusM, {}};
    path.push(steer, gear, length_m);
    return path;
}

// A random word of arcs and straights, each forward or in reverse.
Path random_path(Rng& rng, int segments, double max_length_m) {
    Path path{rng.pose(200.0), kRadiusM, {}};
    for (int i = 0; i < segments; ++i) {
        const double pick = rng.uniform(0.0, 3.0);
        const Steer steer = pick < 1.0 ? Steer::Left : pick < 2.0 ? Steer::Right : Steer::Straight;
        const Gear gear = rng.uniform(0.0, 1.0) < 0.3 ? Gear::Reverse : Gear::Forward;
        path.push(steer, gear, rng.uniform(0.0, max_length_m));
    }
    return path;
}

double perimeter_m(const Envelope& e) {
    double total_m = 0.0;
    for (const Polygon& o : e.outlines)
        for (std::size_t i = 0; i < o.size(); ++i) total_m += norm(o[(i + 1) % o.size()] - o[i]);
    return total_m;
}

}  // namespace

TEST_CASE("a straight along the body's axis sweeps exactly the hull: a rectangle of body length plus the straight") {
    for (const Gear gear : {Gear::Forward, Gear::Reverse}) {
        const double length_m = 50.0;
        const Path path = one_segment({12.0, -7.0, 0.3}, Steer::Straight, gear, length_m);
        const Envelope e = swept_envelope(path, kTruck);
        REQUIRE(e.outlines.size() == 1);
        CHECK(!Envelope::is_hole(e.outlines[0]));
        CHECK(e.outlines[0].size() == 4);
        const double exact_m2 = (kTruck.front_m + kTruck.rear_m + length_m) * 2.0 * kTruck.half_width_m;
        CHECK(e.area_m2() >= exact_m2);
        // Only the 0.1 mm grid's margin beyond it.
        CHECK(e.area_m2() <= exact_m2 + 2e-4 * perimeter_m(e));
        check_path(path);
    }
}

TEST_CASE("a body turning 90 degrees about a centre beside its rear edge: a rectangle and an annular sector") {
    // With no overhang behind the axle the rear edge points at the centre, and
    // every circle about it meets the body in one arc, so the swept area is the
    // body's and the annulus's between its nearest (r - w/2) and farthest
    // (hypot(front, r + w/2)) points over the turn.
    const BodyShape body{9.9, 0.0, 3.8};
    for (const Steer steer : {Steer::Left, Steer::Right}) {
        const double turn_rad = kHalfPi;
        const Path path = one_segment({-40.0, 5.0, 1.0}, steer, Gear::Forward, turn_rad * kRadiusM);
        const Envelope e = swept_envelope(path, body);
        const double near_m = kRadiusM - body.half_width_m;
        const double far_m = std::hypot(body.front_m, kRadiusM + body.half_width_m);
        const double exact_m2 =
            body.front_m * 2.0 * body.half_width_m + 0.5 * turn_rad * (far_m * far_m - near_m * near_m);
        CAPTURE(exact_m2);
        CHECK(e.area_m2() >= exact_m2);
        CHECK(e.area_m2() <= exact_m2 + kEnvelopeToleranceM * perimeter_m(e));
        check_path(path, body);
    }
}

TEST_CASE("a 90 degree arc of Table 1's truck, overhang and all, against the brute force") {
    check_path(one_segment({0.0, 0.0, 0.0}, Steer::Left, Gear::Forward, kHalfPi * kRadiusM));
    check_path(one_segment({0.0, 0.0, 0.0}, Steer::Right, Gear::Forward, kHalfPi * kRadiusM));
}

TEST_CASE("a segment driven in reverse sweeps what the same segment forward sweeps") {
    for (const Steer steer : {Steer::Left, Steer::Right, Steer::Straight}) {
        const Pose start{3.0, 4.0, 0.7};
        const Path forward = one_segment(start, steer, Gear::Forward, 45.0);
        // Back along the same circle (or line) from where the forward one ends.
        const Path back = one_segment(forward.end_pose(), steer, Gear::Reverse, 45.0);
        CHECK(position_error_m(back.end_pose(), start) < 1e-9);
        const Envelope a = swept_envelope(forward, kTruck), b = swept_envelope(back, kTruck);
        CHECK(std::fabs(a.area_m2() - b.area_m2()) <= kEnvelopeToleranceM * perimeter_m(a));
        check_path(back);
    }
}

TEST_CASE("random words of arcs and straights, forward and reverse, against the brute force" * kSweep) {
    Rng rng(2024);
    for (int i = 0; i < 16; ++i) {
        CAPTURE(i);
        const Path path = random_path(rng, 2 + i % 4, 35.0);
        CAPTURE(path.form());
        check_path(path);
    }
}

TEST_CASE("long arcs that loop back over the path leave holes, and the brute force still holds") {
    // An S-shaped pair of near-full circles crosses itself.
    Path path{{0.0, 0.0, 0.0}, kRadiusM, {}};
    path.push(Steer::Left, Gear::Forward, 1.9 * kPi * kRadiusM);
    path.push(Steer::Straight, Gear::Forward, 20.0);
    const Envelope e = swept_envelope(path, kTruck);
    int holes = 0;
    for (const Polygon& o : e.outlines) holes += Envelope::is_hole(o) ? 1 : 0;
    CHECK(holes == 1);  // the circle's middle, which the body never reaches
    CHECK(!e.contains({0.0, kRadiusM}));
    check_path(path);
}

TEST_CASE("a tighter tolerance gives more vertices, and still holds") {
    const Path path = one_segment({0.0, 0.0, 0.0}, Steer::Left, Gear::Forward, kPi * kRadiusM);
    const Envelope coarse = swept_envelope(path, kTruck, 0.2), fine = swept_envelope(path, kTruck, 0.01);
    std::size_t coarse_n = 0, fine_n = 0;
    for (const Polygon& o : coarse.outlines) coarse_n += o.size();
    for (const Polygon& o : fine.outlines) fine_n += o.size();
    CHECK(fine_n > coarse_n);
    CHECK(fine.area_m2() < coarse.area_m2());
    check_against_oracle(coarse, {&path}, kTruck, 0.2);
    check_against_oracle(fine, {&path}, kTruck, 0.01);
}

TEST_CASE("a route variant's envelope is the union of its sections' and holds for the demo") {
    const Scene scene = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    const Solution solution = solve(scene);
    const std::vector<RouteEnvelopes> envelopes = route_envelopes(scene, solution);
    REQUIRE(envelopes.size() == solution.routes.size());
    const BodyShape body = body_shape(scene.truck);
    for (std::size_t i = 0; i < solution.routes.size(); ++i) {
        for (const auto& [variant, e] : {std::pair{&solution.routes[i].turntable, &envelopes[i].turntable},
                                         std::pair{&solution.routes[i].reverse, &envelopes[i].reverse}}) {
            std::vector<const Path*> paths;
            double sections_m2 = 0.0;
            for (const Section& s : variant->sections) {
                paths.push_back(&s.path);
                sections_m2 = std::max(sections_m2, swept_envelope(s.path, body).area_m2());
            }
            CHECK(e->area_m2() >= sections_m2);  // no section's region is lost
            check_against_oracle(*e, paths, body, kEnvelopeToleranceM);
        }
    }
}

TEST_CASE("the envelope far from the origin is as good as near it") {
    Rng rng(99);
    Path path = random_path(rng, 4, 30.0);
    path.start.x_m += 3.0e6;
    path.start.y_m -= 7.0e6;
    check_path(path);
}

TEST_CASE("an envelope of nothing, of a standing truck, and of coordinates that are not numbers") {
    CHECK(swept_envelope(std::vector<const Path*>{}, kTruck).outlines.empty());
    const Path standing{{5.0, 6.0, 2.0}, kRadiusM, {}};
    const Envelope still = swept_envelope(standing, kTruck);
    REQUIRE(still.outlines.size() == 1);
    CHECK(still.area_m2() == doctest::Approx(12.9 * 7.6).epsilon(1e-3));
    check_path(standing);

    Path bad = standing;
    bad.start.x_m = NAN;
    const Envelope none = swept_envelope(bad, kTruck);
    CHECK(!none.ok);
    CHECK(none.outlines.empty());
    Path huge = standing;
    huge.push(Steer::Left, Gear::Forward, 1e300);
    CHECK(!swept_envelope(huge, kTruck).ok);
}

TEST_CASE("the arc steps are capped: an absurdly long spiral of arcs stays bounded and conservative") {
    Path path{{0.0, 0.0, 0.0}, kRadiusM, {}};
    for (int i = 0; i < 100; ++i) path.push(i % 2 ? Steer::Left : Steer::Right, Gear::Forward, 1.9 * kPi * kRadiusM);
    const Envelope e = swept_envelope(path, kTruck, kMinEnvelopeToleranceM);
    CHECK(e.ok);
    CHECK(e.excess_m > kMinEnvelopeToleranceM);  // the cap coarsened the steps, and says so
    CHECK(std::isfinite(e.excess_m));
}
