// Crossings between routes on the demo, in both variants, against brute force:
// every pair of sections of two routes crossed as dense polylines, the
// crossings near a point both routes pass left out by the same rule.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "crossing_oracle.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/crossings.h"
#include "haulpath/scene/solve.h"
#include "test_support.h"
#include "test_files.h"
#include "sweep.h"

using haulpath::test::kDemo;

using namespace haulpath;

namespace {

constexpr double kStepM = 0.1;  // the polylines' chords

struct Expected {
    int route_a, route_b;
    Vec2 at;
};

// The crossings brute force finds between routes, away from shared points.
std::vector<Expected> brute_route_crossings(const Scene& scene, const Solution& solution, CrossingVariant variant) {
    std::vector<Expected> out;
    const auto variant_of = [&](const RouteResult& r) -> const VariantResult& {
        return variant == CrossingVariant::Turntable ? r.turntable : r.reverse;
    };
    for (std::size_t i = 0; i < solution.routes.size(); ++i) {
        for (std::size_t j = i + 1; j < solution.routes.size(); ++j) {
            const RouteResult &a = solution.routes[i], &b = solution.routes[j];
            std::vector<Vec2> shared;
            for (const EntryExitPair& p : scene.pairs)
                if (a.pair == b.pair && p.name == a.pair) shared = {p.entry.position(), p.exit.position()};
            for (const DumpPoint& d : scene.dumps)
                if (a.dump == b.dump && d.name == a.dump) shared.push_back(d.pose.position());
            for (const Section& sa : variant_of(a).sections) {
                for (const Section& sb : variant_of(b).sections) {
                    for (const test::BruteCrossing& c : test::brute_crossings(sa.path, sb.path, kStepM)) {
                        // Chords of one trace driven twice (a stretch two
                        // routes share) cross at no angle: not a crossing.
                        const double angle_deg = test::line_angle_deg(sa.path.pose_at(c.along_a_m).heading_rad,
                                                                      sb.path.pose_at(c.along_b_m).heading_rad);
                        if (angle_deg < 1.0) continue;
                        const bool near_shared = std::any_of(shared.begin(), shared.end(), [&](Vec2 p) {
                            return std::hypot(p.x_m - c.at.x_m, p.y_m - c.at.y_m) <= scene.truck.body_length_m;
                        });
                        if (!near_shared) out.push_back({static_cast<int>(i), static_cast<int>(j), c.at});
                    }
                }
            }
        }
    }
    return out;
}

void check_against_brute_force(const Scene& scene, CrossingVariant variant) {
    const Solution solution = solve(scene);
    const RouteCrossings found = route_crossings(scene, solution, variant);
    const std::vector<Expected> brute = brute_route_crossings(scene, solution, variant);
    // Every crossing brute force sees is found, between the same routes...
    for (const Expected& e : brute) {
        CHECK(std::any_of(found.crossings.begin(), found.crossings.end(), [&](const RouteCrossing& c) {
            return c.route_a == e.route_a && c.route_b == e.route_b &&
                   std::hypot(c.at.x_m - e.at.x_m, c.at.y_m - e.at.y_m) < 0.05;
        }));
    }
    // ...and every one found, at a visible angle, is one brute force sees; each
    // lies on both trips where it says, at the angle their poses make there.
    int sum = 0;
    for (const RouteCrossing& c : found.crossings) {
        CAPTURE(c.route_a);
        CAPTURE(c.route_b);
        const VariantResult& va = variant == CrossingVariant::Turntable ? solution.routes[c.route_a].turntable
                                                                         : solution.routes[c.route_a].reverse;
        const VariantResult& vb = variant == CrossingVariant::Turntable ? solution.routes[c.route_b].turntable
                                                                         : solution.routes[c.route_b].reverse;
        double before_a_m = 0.0, before_b_m = 0.0;
        for (int s = 0; s < c.section_a; ++s) before_a_m += va.sections[s].path.length_m();
        for (int s = 0; s < c.section_b; ++s) before_b_m += vb.sections[s].path.length_m();
        const Pose pa = va.sections[c.section_a].path.pose_at(c.along_a_m - before_a_m);
        const Pose pb = vb.sections[c.section_b].path.pose_at(c.along_b_m - before_b_m);
        CHECK(std::hypot(pa.x_m - c.at.x_m, pa.y_m - c.at.y_m) < 1e-6);
        CHECK(std::hypot(pb.x_m - c.at.x_m, pb.y_m - c.at.y_m) < 1e-6);
        if (!c.touching) CHECK(std::fabs(c.angle_deg - test::line_angle_deg(pa.heading_rad, pb.heading_rad)) < 0.01);
        CHECK(c.flagged == (c.angle_deg < scene.solver.min_crossing_angle_deg));
        CHECK(c.reversing_a == (va.sections[c.section_a].gear == Gear::Reverse));
        if (!c.touching && c.angle_deg >= 1.0) {
            CHECK(std::any_of(brute.begin(), brute.end(), [&](const Expected& e) {
                return e.route_a == c.route_a && e.route_b == c.route_b &&
                       std::hypot(c.at.x_m - e.at.x_m, c.at.y_m - e.at.y_m) < 0.05;
            }));
        }
    }
    // Every side-by-side stretch is one: its trucks' centrelines, densely
    // sampled, come no nearer than it says and are nearer than the width at
    // its middle.
    const auto sections_of = [&](int route) -> const std::vector<Section>& {
        return (variant == CrossingVariant::Turntable ? solution.routes[route].turntable
                                                      : solution.routes[route].reverse).sections;
    };
    std::vector<std::vector<test::Chord>> dense(solution.routes.size());
    const auto distance_to = [&](Vec2 p, int route) {
        if (dense[route].empty())
            for (const Section& s : sections_of(route))
                for (const test::Chord& c : test::chords(s.path, 0.05)) dense[route].push_back(c);
        double best_m = INFINITY;
        for (const test::Chord& c : dense[route]) {
            const double ux = c.b.x_m - c.a.x_m, uy = c.b.y_m - c.a.y_m, len2 = ux * ux + uy * uy;
            const double t = len2 > 0.0 ? std::clamp(((p.x_m - c.a.x_m) * ux + (p.y_m - c.a.y_m) * uy) / len2, 0.0, 1.0) : 0.0;
            best_m = std::min(best_m, std::hypot(p.x_m - c.a.x_m - t * ux, p.y_m - c.a.y_m - t * uy));
        }
        return best_m;
    };
    const auto trip_point = [&](int route, double along_m) {
        for (const Section& s : sections_of(route)) {
            if (along_m <= s.path.length_m()) return s.path.pose_at(along_m).position();
            along_m -= s.path.length_m();
        }
        return sections_of(route).back().path.end_pose().position();
    };
    int side_by_side = 0;
    for (const SharedStretch& s : found.shared) {
        if (!s.side_by_side) continue;
        ++side_by_side;
        CHECK(s.length_m() > 0.0);
        CHECK(distance_to(trip_point(s.route_a, 0.5 * (s.from_a_m + s.to_a_m)), s.route_b) < scene.truck.body_width_m);
        double least_m = INFINITY;
        for (double along_m = s.from_a_m; along_m <= s.to_a_m; along_m += 0.25)
            least_m = std::min(least_m, distance_to(trip_point(s.route_a, along_m), s.route_b));
        CHECK(s.gap_m <= least_m + 0.05);
        CHECK(s.gap_m >= least_m - 0.3);
    }
    CHECK(found.side_by_side == side_by_side);
    for (int count : found.per_route) sum += count;
    CHECK(sum == 2 * static_cast<int>(found.crossings.size()));
    CHECK(found.flagged == std::count_if(found.crossings.begin(), found.crossings.end(),
                                         [](const RouteCrossing& c) { return c.flagged; }));
    MESSAGE(std::string(variant == CrossingVariant::Turntable ? "turntable: " : "reverse: ")
            << found.crossings.size() << " crossings, " << found.flagged << " flagged, " << found.shared.size()
            << " shared stretches; brute force saw " << brute.size());
}

}  // namespace

TEST_CASE("the demo's crossings in both variants, as brute force finds them") {
    const Scene demo = load_project(kDemo).scene;
    check_against_brute_force(demo, CrossingVariant::Turntable);
    check_against_brute_force(demo, CrossingVariant::Reverse);
    // Its reverse points placed by the rule, and without the barriers.
    Scene unpinned = demo;
    for (RouteSettings& r : unpinned.routes) r.reverse_point.reset();
    check_against_brute_force(unpinned, CrossingVariant::Reverse);
    Scene open = demo;
    open.barriers.clear();
    open.site.boundary.reset();
    check_against_brute_force(open, CrossingVariant::Turntable);
    check_against_brute_force(open, CrossingVariant::Reverse);
}

TEST_CASE("random sites: many routes, every crossing found, none invented" * kSweep) {
    test::Rng rng(1222);
    for (int site = 0; site < 10; ++site) {
        CAPTURE(site);
        Scene scene;
        for (int p = 0; p < 2; ++p)
            scene.pairs.push_back({"P" + std::to_string(p), rng.pose(150.0), rng.pose(150.0)});
        for (int d = 0; d < 3; ++d) scene.dumps.push_back({"D" + std::to_string(d), rng.pose(60.0)});
        check_against_brute_force(scene, CrossingVariant::Turntable);
        check_against_brute_force(scene, CrossingVariant::Reverse);
    }
}

TEST_CASE("two routes square across each other; the rule flags a shallow crossing; shared points are no conflict") {
    Scene scene;
    scene.truck.turning_radius_m = 20.0;
    // West to east and south to north, each through a dump well past the crossing.
    scene.pairs = {{"WE", {-200.0, 0.0, 0.0}, {-200.0, -40.0, kPi}}, {"SN", {0.0, -200.0, kHalfPi}, {40.0, -200.0, -kHalfPi}}};
    scene.dumps = {{"East", {150.0, 0.0, kPi}}, {"North", {0.0, 150.0, -kHalfPi}}};
    const Solution solution = solve(scene);
    REQUIRE(solution.routes.size() == 4);
    const RouteCrossings found = route_crossings(scene, solution, CrossingVariant::Turntable);
    // WE -> East and SN -> North cross at the origin, square.
    const auto square = std::find_if(found.crossings.begin(), found.crossings.end(), [&](const RouteCrossing& c) {
        return solution.routes[c.route_a].pair == "WE" && solution.routes[c.route_a].dump == "East" &&
               solution.routes[c.route_b].pair == "SN" && solution.routes[c.route_b].dump == "North";
    });
    REQUIRE(square != found.crossings.end());
    CHECK(square->at.x_m == doctest::Approx(0.0).scale(1.0));
    CHECK(square->at.y_m == doctest::Approx(0.0).scale(1.0));
    CHECK(square->angle_deg == doctest::Approx(90.0));
    CHECK(square->along_a_m == doctest::Approx(200.0));
    CHECK_FALSE(square->flagged);
    // No crossing within a truck length of an entry, exit or dump two routes share.
    for (const RouteCrossing& c : found.crossings) {
        const RouteResult &a = solution.routes[c.route_a], &b = solution.routes[c.route_b];
        for (const DumpPoint& d : scene.dumps)
            if (a.dump == b.dump && d.name == a.dump) CHECK(norm(c.at - d.pose.position()) > scene.truck.body_length_m);
        for (const EntryExitPair& p : scene.pairs) {
            if (a.pair != b.pair || p.name != a.pair) continue;
            CHECK(norm(c.at - p.entry.position()) > scene.truck.body_length_m);
            CHECK(norm(c.at - p.exit.position()) > scene.truck.body_length_m);
        }
    }
    // Raise the rule past 90: every crossing is flagged.
    scene.solver.min_crossing_angle_deg = 90.0;
    const RouteCrossings strict = route_crossings(scene, solution, CrossingVariant::Turntable);
    CHECK(strict.flagged == static_cast<int>(std::count_if(strict.crossings.begin(), strict.crossings.end(),
                                                            [](const RouteCrossing& c) { return c.angle_deg < 90.0; })));
}

TEST_CASE("min_crossing_angle_deg: 70 when absent, 0 to 90, saved and read back") {
    const std::string base = R"({"haulpath_project": 1, "pairs": [], "dumps": [], "solver": {SOLVER}})";
    const auto with = [&](const std::string& solver) {
        std::string text = base;
        text.replace(text.find("SOLVER"), 6, solver);
        return text;
    };
    CHECK(parse_project(with(""), "p.json", ".").scene.solver.min_crossing_angle_deg == 70.0);
    CHECK(parse_project(with(R"("min_crossing_angle_deg": 45)"), "p.json", ".").scene.solver.min_crossing_angle_deg == 45.0);
    CHECK(parse_project(with(R"("min_crossing_angle_deg": 0)"), "p.json", ".").scene.solver.min_crossing_angle_deg == 0.0);
    CHECK(parse_project(with(R"("min_crossing_angle_deg": 90)"), "p.json", ".").scene.solver.min_crossing_angle_deg == 90.0);
    for (const char* bad : {"95", "-1", "\"steep\"", "null"}) {
        CAPTURE(bad);
        try {
            parse_project(with(std::string(R"("min_crossing_angle_deg": )") + bad), "p.json", ".");
            FAIL("accepted");
        } catch (const ProjectError& e) {
            const std::string message = e.what();
            CHECK(message.rfind("p.json: /solver/min_crossing_angle_deg: ", 0) == 0);
        }
    }
    CHECK_THROWS_WITH_AS(parse_project(with(R"("min_crossing_angle_deg": 95)"), "p.json", "."),
                         "p.json: /solver/min_crossing_angle_deg: must be from 0 to 90 degrees, got 95", ProjectError);
    Scene scene;
    scene.solver.min_crossing_angle_deg = 62.5;
    CHECK(parse_project(serialize_project(scene), "p.json", ".").scene.solver.min_crossing_angle_deg == 62.5);
}

namespace {

// A route whose turntable trip is the one given section.
RouteResult route_on(const std::string& name, const Path& path) {
    RouteResult r;
    r.pair = name;
    r.dump = name;
    Section s;
    s.path = path;
    r.turntable.sections = {s};
    return r;
}

Path straight(Pose start, double length_m) {
    Path p;
    p.start = start;
    p.turning_radius_m = 20.0;
    p.push(Steer::Straight, Gear::Forward, length_m);
    return p;
}

Path arc(Pose start, double radius_m, Steer side, double length_m) {
    Path p;
    p.start = start;
    p.turning_radius_m = radius_m;
    p.push(side, Gear::Forward, length_m);
    return p;
}

std::vector<SharedStretch> alongside(const Scene& scene, const Solution& solution) {
    std::vector<SharedStretch> out;
    for (const SharedStretch& s : route_crossings(scene, solution, CrossingVariant::Turntable).shared)
        if (s.side_by_side) out.push_back(s);
    return out;
}

}  // namespace

TEST_CASE("side by side: trucks whose bodies would overlap without their paths meeting") {
    Scene scene;  // no pairs or dumps by these names: no shared points
    scene.truck.body_width_m = 7.6;
    SUBCASE("two straights 3 m apart, driven towards each other, over 150 m") {
        Solution solution;
        solution.routes = {route_on("A", straight({-100.0, 0.0, 0.0}, 200.0)),
                           route_on("B", straight({50.0, 3.0, kPi}, 300.0))};
        const std::vector<SharedStretch> found = alongside(scene, solution);
        REQUIRE(found.size() == 1);
        // A is beside B from x = -100 (B's end at x = -250 is past it) to x = 50
        // (B's start), and within the width a little past it: sqrt(7.6^2 - 3^2).
        const double past_m = std::sqrt(7.6 * 7.6 - 9.0);
        CHECK(std::fabs(found[0].from_a_m - (0.0)) <= 1e-9);
        CHECK(std::fabs(found[0].to_a_m - (150.0 + past_m)) <= 0.05);
        CHECK(found[0].gap_m == doctest::Approx(3.0));
        CHECK_FALSE(found[0].same_direction);
        CHECK(route_crossings(scene, solution, CrossingVariant::Turntable).side_by_side == 1);
        // Further apart than the width: none.
        solution.routes[1] = route_on("B", straight({50.0, 8.0, kPi}, 300.0));
        CHECK(alongside(scene, solution).empty());
    }
    SUBCASE("a run that ends near the edge of the other path's reach: both ends where the width is reached") {
        Solution solution;
        // B beside A, 0.5 m off, from x = -50 to 0: A is within the width
        // from x = -50 - sqrt(7.6^2 - 0.5^2) to its mirror past x = 0. The
        // point of A's after each end lies past B's extent grown by the
        // width, and is still measured, so that the end is found between.
        solution.routes = {route_on("A", straight({-100.0, 0.0, 0.0}, 200.0)),
                           route_on("B", straight({-50.0, 0.5, 0.0}, 50.0))};
        const std::vector<SharedStretch> found = alongside(scene, solution);
        REQUIRE(found.size() == 1);
        const double past_m = std::sqrt(7.6 * 7.6 - 0.25);
        CHECK(std::fabs(found[0].from_a_m - (50.0 - past_m)) <= 0.05);
        CHECK(std::fabs(found[0].to_a_m - (100.0 + past_m)) <= 0.05);
        CHECK(found[0].same_direction);
    }
    SUBCASE("concentric arcs 4 m apart, the same way round") {
        Solution solution;
        // A quarter turn left about the origin at 20 m, another at 24 m.
        solution.routes = {route_on("A", arc({20.0, 0.0, kHalfPi}, 20.0, Steer::Left, 20.0 * kHalfPi)),
                           route_on("B", arc({24.0, 0.0, kHalfPi}, 24.0, Steer::Left, 24.0 * kHalfPi))};
        const std::vector<SharedStretch> found = alongside(scene, solution);
        REQUIRE(found.size() == 1);
        CHECK(std::fabs(found[0].length_m() - (20.0 * kHalfPi)) <= 0.05);
        CHECK(found[0].gap_m == doctest::Approx(4.0).epsilon(1e-3));
        CHECK(found[0].same_direction);
    }
    SUBCASE("a path that stops short of another, square to it: the bodies still meet") {
        Solution solution;
        solution.routes = {route_on("A", straight({-100.0, 0.0, 0.0}, 200.0)),
                           route_on("B", straight({0.0, 5.0, kHalfPi}, 100.0))};
        const std::vector<SharedStretch> found = alongside(scene, solution);
        REQUIRE(found.size() == 1);
        // Within 7.6 m of B's first point (0, 5): |x| < sqrt(7.6^2 - 5^2).
        const double half_m = std::sqrt(7.6 * 7.6 - 25.0);
        CHECK(std::fabs(found[0].from_a_m - (100.0 - half_m)) <= 0.05);
        CHECK(std::fabs(found[0].to_a_m - (100.0 + half_m)) <= 0.05);
        CHECK(found[0].gap_m == doctest::Approx(5.0).epsilon(1e-3));
    }
    SUBCASE("paths that cross: a crossing, not a side-by-side stretch") {
        Solution solution;
        solution.routes = {route_on("A", straight({-100.0, 0.0, 0.0}, 200.0)),
                           route_on("B", straight({-100.0, -10.0, 0.2}, 200.0))};
        const RouteCrossings found = route_crossings(scene, solution, CrossingVariant::Turntable);
        CHECK(found.crossings.size() == 1);
        CHECK(found.side_by_side == 0);
    }
    SUBCASE("one lane out of a point both routes pass, driven the same way: a queue, not a conflict") {
        scene.pairs = {{"A", {-100.0, 0.0, 0.0}, {-100.0, 50.0, kPi}}};
        Solution solution;
        // Both leave A's entry, 2 m apart in heading... one straight on, the
        // other a gentle turn away.
        solution.routes = {route_on("A", straight({-100.0, 0.0, 0.0}, 200.0)),
                           route_on("A", arc({-100.0, 0.0, 0.0}, 300.0, Steer::Left, 200.0))};
        CHECK(alongside(scene, solution).empty());
    }
}
