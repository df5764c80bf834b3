// Every route found on sites made to be hard (tests/support/hard_scenes.h),
// each path held clear by the dense sampler of clearance_oracle.h; and, where
// a route has no path, a message whose every gap is that gap's real width.
#include <doctest/doctest.h>

#include <cstdint>
#include <regex>

#include "clearance_oracle.h"
#include "hard_scenes.h"
#include "haulpath/scene/solve.h"
#include "haulpath/site/body.h"
#include "haulpath/site/walled_apart.h"
#include "test_files.h"

using namespace haulpath;
using haulpath::test::kDemo;

namespace {

// The body is placed every 5 cm along each section and its distance to each
// barrier near it, and to the boundary, worked by the oracle's geometry.
constexpr double kSampleStepM = 0.05;

void check_clear(const Scene& scene, const Section& section) {
    const BodyShape body = body_shape(scene.truck);
    const double margin_m = scene.truck.clearance_m - 1e-6;
    std::vector<Box> boxes;
    for (const Barrier& b : scene.barriers) boxes.push_back(bounding_box(b.vertices));
    const double length_m = section.path.length_m();
    const int n = std::max(1, static_cast<int>(std::ceil(length_m / kSampleStepM)));
    double least_m = INFINITY;
    for (int i = 0; i <= n; ++i) {
        const std::vector<Vec2> placed =
            test::body_at(test::pose_along(section.path, length_m * i / n), body.front_m, body.rear_m, body.half_width_m);
        const Box box = bounding_box(placed);
        for (std::size_t k = 0; k < scene.barriers.size(); ++k)
            if (box_distance(box, boxes[k]) < margin_m)
                least_m = std::min(least_m, test::static_distance(placed, scene.barriers[k].vertices));
        if (scene.site.boundary) least_m = std::min(least_m, test::static_inside_distance(placed, *scene.site.boundary));
    }
    CHECK(least_m >= margin_m);
}

// The width of the gap between two outlines, by this file's own geometry:
// none where their edges cross or one lies inside the other, else the least
// distance from a vertex of either to an edge of the other.
double oracle_gap_m(const Polygon& a, const Polygon& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j)
            if (test::crossing(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return 0.0;
    if (test::inside(a[0], b) || test::inside(b[0], a)) return 0.0;
    double least_m = INFINITY;
    for (const auto& [points, edges] : {std::pair{&a, &b}, std::pair{&b, &a}})
        for (Vec2 p : *points)
            for (std::size_t j = 0; j < edges->size(); ++j)
                least_m = std::min(least_m, test::seg_point(p, (*edges)[j], (*edges)[(j + 1) % edges->size()]));
    return least_m;
}

const Polygon& outline_named(const Scene& scene, const std::string& name) {
    if (name == "the boundary") return *scene.site.boundary;
    for (const Barrier& b : scene.barriers)
        if (b.name == name) return b.vertices;
    FAIL("no outline named " << name);
    static const Polygon none;
    return none;
}

// Every gap a message names is there, as wide as it says to the decimal.
int check_gaps_named(const Scene& scene, const std::string& message) {
    static const std::regex gap_words("the gap between (.+?) and (.+?) is ([0-9]+\\.[0-9]) m");
    int named = 0;
    for (std::sregex_iterator it(message.begin(), message.end(), gap_words), end; it != end; ++it, ++named) {
        CAPTURE(message);
        const double width_m = oracle_gap_m(outline_named(scene, (*it)[1]), outline_named(scene, (*it)[2]));
        CHECK(width_m > 0.0);
        CHECK(std::fabs(std::stod((*it)[3]) - width_m) <= 0.051);
    }
    return named;
}

}  // namespace

TEST_CASE("on sites made to be hard every route is found in both variants, clear by dense sampling") {
    for (const test::HardScene& hard : test::hard_scenes(kDemo)) {
        CAPTURE(hard.name);
        const Solution solution = solve(hard.scene);
        REQUIRE(solution.routes.size() == hard.scene.pairs.size() * hard.scene.dumps.size());
        for (const RouteResult& route : solution.routes) {
            CAPTURE(route.pair + " -> " + route.dump);
            CHECK(route.error == "");
            for (const VariantResult* v : {&route.turntable, &route.reverse}) {
                CHECK(v->error == "");
                REQUIRE(v->solved());
                CHECK(v->clearance.ok());
                for (const Section& section : v->sections) check_clear(hard.scene, section);
            }
        }
    }
}

TEST_CASE("the U-trap can be left: a half turn from the entry and on out of the U keeps clear") {
    // The witness that the U-trap has a way out, placed by hand and checked
    // by the sampler alone.
    for (const test::HardScene& hard : test::hard_scenes(kDemo)) {
        if (hard.name != "U-trap") continue;
        const Scene& scene = hard.scene;
        Section out{SectionKind::Inbound, "", {}, Gear::Forward};
        out.path.start = scene.pairs[0].entry;
        out.path.turning_radius_m = scene.truck.turning_radius_m;
        out.path.push(Steer::Left, Gear::Forward, kPi * scene.truck.turning_radius_m);
        out.path.push(Steer::Straight, Gear::Forward, 150.0);
        CHECK(out.path.end_pose().x_m < -100.0);  // past the U's open end
        check_clear(scene, out);
    }
}

TEST_CASE("a dump walled in by overlapping walls: no path, and no gap named between walls that overlap") {
    Scene scene = test::hard_base(kDemo);
    scene.pairs = {test::hard_pair("West", -150, 0, 90, 0, -15)};
    scene.dumps = {test::hard_dump("Inside", 0, 0, 90)};
    scene.barriers = {test::hard_box("Wall N", -42, 38, 42, 44), test::hard_box("Wall S", -42, -44, 42, -38),
                      test::hard_box("Wall E", 38, -42, 44, 42), test::hard_box("Wall W", -44, -42, -38, 42)};
    const Solution solution = solve(scene);
    REQUIRE(solution.routes.size() == 1);
    for (const VariantResult* v : {&solution.routes[0].turntable, &solution.routes[0].reverse}) {
        CHECK_FALSE(v->solved());
        CHECK(v->error.find("no clear path from West entry to ") == 0);
        CHECK(check_gaps_named(scene, v->error) == 0);
        // The walls shut the dump in: said as such, not as a search that ran
        // out of work. The disc the body holds about its rear axle: its 3 m
        // overhang and 1 m of margin each side.
        CHECK(v->error.find(": the barriers wall West entry apart from ") != std::string::npos);
        CHECK(v->error.find(": no way between them is even 8.0 m wide (the body needs 9.6 m)") != std::string::npos);
    }
}

TEST_CASE("a wall across the demo's pad over its berms: the east entry is cut off, and every gap named is real") {
    Scene scene = load_project(kDemo).scene;
    scene.barriers.push_back(test::hard_box("Wall", 100, -120, 110, 60));
    const Solution solution = solve(scene);
    int cut_off = 0;
    for (const RouteResult& route : solution.routes)
        for (const VariantResult* v : {&route.turntable, &route.reverse}) {
            CAPTURE(v->error);
            check_gaps_named(scene, v->error);
            if (route.pair == "East") {
                CHECK_FALSE(v->solved());
                CHECK(v->error.find(": every way out of East entry runs within 1.0 m of Wall in its first ") !=
                      std::string::npos);
                ++cut_off;
            } else {
                CHECK(v->solved());
            }
        }
    CHECK(cut_off == 4);

    // Ways out of East entry placed by hand, checked by the sampler alone:
    // a turn either way for a part of the first 40 m, then straight on;
    // each comes within the margin of the wall.
    const BodyShape body = body_shape(scene.truck);
    const Polygon& wall = scene.barriers.back().vertices;
    for (const Steer steer : {Steer::Left, Steer::Right})
        for (double turn_m = 0.0; turn_m <= 40.0; turn_m += 2.5) {
            CAPTURE(turn_m);
            Path out;
            out.start = scene.pairs[1].entry;
            out.turning_radius_m = scene.truck.turning_radius_m;
            if (turn_m > 0.0) out.push(steer, Gear::Forward, turn_m);
            out.push(Steer::Straight, Gear::Forward, 40.0 - turn_m);
            CHECK(test::brute_clearance(out, body, wall, kSampleStepM).clearance_m < scene.truck.clearance_m);
        }
}

TEST_CASE("the door narrower than the body is named at its real width") {
    Scene scene = test::hard_base(kDemo);
    scene.pairs = {test::hard_pair("West", -200, 0, 90, 0, -20)};
    scene.dumps = {test::hard_dump("Pocket", 0, 0, 0)};
    scene.barriers = {test::hard_box("North wall", -46, 40, 46, 46), test::hard_box("South wall", -46, -46, 46, -40),
                      test::hard_box("East wall", 40, -40, 46, 40), test::hard_box("West wall north", -46, 4.55, -40, 40),
                      test::hard_box("West wall south", -46, -40, -40, -4.55)};
    const Solution solution = solve(scene);
    REQUIRE(solution.routes.size() == 1);
    CHECK(check_gaps_named(scene, solution.routes[0].turntable.error) == 1);
}

TEST_CASE("the walled-apart test never parts two places a clear path joins") {
    // Every pair's entry and every dump of the hard sites is joined by the
    // paths the first case holds clear; the test must not say otherwise.
    for (const test::HardScene& hard : test::hard_scenes(kDemo)) {
        CAPTURE(hard.name);
        const Scene& scene = hard.scene;
        const Obstacles obstacles(scene.barriers, scene.site.boundary ? &*scene.site.boundary : nullptr);
        for (const EntryExitPair& pair : scene.pairs)
            for (const DumpPoint& dump : scene.dumps)
                CHECK(walled_apart(obstacles, body_shape(scene.truck), scene.truck.clearance_m, pair.entry.position(),
                                   dump.pose.position())
                          .walled == Walled::Joined);
    }
}

namespace {

// A stream of numbers in [0, 1) of this file's own (a 64-bit linear
// congruential generator, Knuth's constants), so that the site is the same
// on every standard library.
struct Numbers {
    std::uint64_t state;
    double next() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    }
    double between(double a, double b) { return a + (b - a) * next(); }
};

// The body placed along every section of a solution's paths, every 0.5 m,
// each placing with its box.
struct Placed {
    std::vector<Vec2> corners;
    Box box;
};

std::vector<Placed> bodies_along(const Scene& scene, const Solution& solution) {
    const BodyShape body = body_shape(scene.truck);
    std::vector<Placed> placed;
    for (const RouteResult& route : solution.routes)
        for (const VariantResult* v : {&route.turntable, &route.reverse})
            for (const Section& section : v->sections)
                for (double s = 0.0; s <= section.path.length_m(); s += 0.5) {
                    Placed p{test::body_at(test::pose_along(section.path, s), body.front_m, body.rear_m, body.half_width_m), {}};
                    for (Vec2 c : p.corners) p.box.add(c);
                    placed.push_back(std::move(p));
                }
    return placed;
}

}  // namespace

TEST_CASE("a many-route site feasible by construction: every route found, clear by dense sampling") {
    // Witness paths first: every route solved on an open yard through a
    // waypoint of its own in each section, so that each takes a way of its
    // own. Then barriers are dropped at random where none comes within the
    // margin and 0.5 m of the body anywhere along a witness: every route has
    // a clear path, and the plain paths (with no waypoints) are often blocked.
    Scene scene = test::hard_base(kDemo);
    scene.site.boundary = test::hard_rectangle(-300, -220, 300, 220);
    Numbers numbers{20261224};
    for (int p = 0; p < 4; ++p)
        scene.pairs.push_back(test::hard_pair("P" + std::to_string(p + 1), -260, -150.0 + 100.0 * p, 90, 0, -15));
    for (int d = 0; d < 4; ++d)
        scene.dumps.push_back(test::hard_dump("D" + std::to_string(d + 1), numbers.between(120, 220),
                                              numbers.between(-150, 150), numbers.between(0, 360)));
    // Each pair's trucks go out through one waypoint and come back through
    // another, whichever dump they serve.
    Scene witness_scene = scene;
    for (const EntryExitPair& pair : scene.pairs) {
        const Pose via{numbers.between(-150, 0), numbers.between(-160, 160), numbers.between(-0.5, 0.5)};
        const Pose back{numbers.between(-150, 0), numbers.between(-160, 160), kPi + numbers.between(-0.5, 0.5)};
        for (const DumpPoint& dump : scene.dumps)
            witness_scene.route_settings_for_edit(pair.name, dump.name).waypoints = {{via}, {via}, {back}};
    }
    const Solution witness = solve(witness_scene);
    for (const RouteResult& route : witness.routes) REQUIRE(route.error == "");
    const std::vector<Placed> keep_clear = bodies_along(scene, witness);
    // Barriers go where the plain paths run, wherever they miss the witnesses.
    const std::vector<Placed> plain = bodies_along(scene, solve(scene));
    int tries = 0;
    while (scene.barriers.size() < 14 && tries++ < 400) {
        const Vec2 at = plain[static_cast<std::size_t>(numbers.between(0, static_cast<double>(plain.size())))].corners[0];
        const Barrier b = test::hard_slab("Block " + std::to_string(scene.barriers.size() + 1), at.x_m, at.y_m,
                                          numbers.between(6, 30), numbers.between(6, 20), numbers.between(0, 180));
        Box box;
        for (Vec2 v : b.vertices) box.add(v);
        bool clear = true;
        for (const Placed& body : keep_clear)
            if (box_distance(box, body.box) < scene.truck.clearance_m + 0.5 &&
                test::static_distance(body.corners, b.vertices) < scene.truck.clearance_m + 0.5) {
                clear = false;
                break;
            }
        if (clear) scene.barriers.push_back(b);
    }
    REQUIRE(scene.barriers.size() >= 8);

    const Solution solution = solve(scene);
    REQUIRE(solution.routes.size() == 16);
    int planned = 0;
    for (const RouteResult& route : solution.routes) {
        CAPTURE(route.pair + " -> " + route.dump);
        CHECK(route.error == "");
        for (const VariantResult* v : {&route.turntable, &route.reverse}) {
            REQUIRE(v->solved());
            planned += v->planning.status == PlanStatus::Planned;
            for (const Section& section : v->sections) check_clear(scene, section);
        }
    }
    // The barriers are in the way: most variants had to plan round them.
    CHECK(planned >= 8);
}

TEST_CASE("a wall right across the demo's pad walls the east entry apart from the dumps, and says so") {
    // The wall runs past the boundary's north and south edges: nothing east of
    // it reaches the dumps west of it, however the truck turns.
    Scene scene = load_project(kDemo).scene;
    scene.barriers.push_back(test::hard_box("Wall", 60, -400, 66, 400));
    const Solution solution = solve(scene);
    int walled = 0;
    for (const RouteResult& route : solution.routes) {
        if (route.pair != "East") continue;
        for (const VariantResult* v : {&route.turntable, &route.reverse}) {
            CAPTURE(v->error);
            CHECK_FALSE(v->solved());
            const bool apart = v->error.find(": the barriers and the boundary wall East entry apart from ") != std::string::npos;
            walled += apart;
            // East -> Rear's turntable path has a waypoint by the wall, which
            // no path gets into: said first, and as true.
            CHECK((apart || v->error.find("every way into waypoint 1 runs within 1.0 m of Wall") != std::string::npos));
        }
    }
    CHECK(walled >= 3);
}
