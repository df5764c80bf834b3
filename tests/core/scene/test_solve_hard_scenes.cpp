// Every route found on sites made to be hard (tests/support/hard_scenes.h),
// each path held clear by the dense sampler of clearance_oracle.h; and, where
// a route has no path, a message whose every gap is that gap's real width.
#include <doctest/doctest.h>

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

// The body is placed every 5 cm along each section, the least distance then
// refined between neighbouring placements.
constexpr double kSampleStepM = 0.05;

void check_clear(const Scene& scene, const Section& section) {
    const BodyShape body = body_shape(scene.truck);
    for (const Barrier& b : scene.barriers) {
        CAPTURE(b.name);
        CHECK(test::brute_clearance(section.path, body, b.vertices, kSampleStepM).clearance_m >=
              scene.truck.clearance_m - 1e-6);
    }
    if (scene.site.boundary)
        CHECK(test::brute_clearance(section.path, body, *scene.site.boundary, kSampleStepM, true).clearance_m >=
              scene.truck.clearance_m - 1e-6);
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
        CHECK(v->error.find(": the barriers and the boundary wall West entry apart from ") != std::string::npos);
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
                ++cut_off;
            } else {
                CHECK(v->solved());
            }
        }
    CHECK(cut_off == 4);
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
