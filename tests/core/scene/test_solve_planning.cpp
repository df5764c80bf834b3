// Routes planned round barriers, end to end from the project to the reports:
// a barrier dropped across the demo's paths, a dump in a room whose door is
// narrower than the body, and the switch that turns planning off.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "clearance_oracle.h"
#include "haulpath/io/project_file.h"
#include "haulpath/report/results_csv.h"
#include "haulpath/report/results_json.h"
#include "haulpath/report/results_table.h"
#include "haulpath/scene/solve.h"
#include "haulpath/site/body.h"
#include "test_files.h"

using haulpath::test::kDemo;

using namespace haulpath;

namespace {

Barrier box(const std::string& name, double x0, double y0, double x1, double y1) {
    return {name, BarrierKind::Other, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// The demo with a block across the West routes' way in.
Scene blocked_demo() {
    Scene scene = load_project(kDemo).scene;
    scene.barriers.push_back(box("Blocker", -80, -70, -55, -30));
    return scene;
}

}  // namespace

TEST_CASE("a barrier across the demo's paths: every route plans round it, clear by dense sampling") {
    const Scene scene = blocked_demo();
    const Solution solution = solve(scene);
    const BodyShape body = body_shape(scene.truck);
    int planned = 0;
    for (const RouteResult& route : solution.routes) {
        CAPTURE(route.pair + " -> " + route.dump);
        REQUIRE(route.error.empty());
        for (const VariantResult* v : {&route.turntable, &route.reverse}) {
            CHECK(v->planning.active);
            CHECK(v->clearance.ok());
            if (v->planning.status == PlanStatus::Planned) ++planned;
            for (const Section& section : v->sections)
                for (const Barrier& b : scene.barriers)
                    CHECK(test::brute_clearance(section.path, body, b.vertices, 0.25).clearance_m >=
                          scene.truck.clearance_m - 1e-6);
        }
    }
    CHECK(planned >= 2);
    // The reports say how each path was found.
    const std::string table = report_table(solution);
    CHECK(table.find("  paths: turntable planned, ") != std::string::npos);
    CHECK(report_json(solution).find("\"status\": \"planned\"") != std::string::npos);
    CHECK(report_csv(solution).find(",clear,path,crossings,crossings_flagged,shared_stretches\n") != std::string::npos);
}

TEST_CASE("with avoid_barriers off the paths are the rules' own, and the barrier is a conflict") {
    Scene scene = blocked_demo();
    scene.solver.avoid_barriers = false;
    const Solution solution = solve(scene);
    bool conflict_with_blocker = false;
    for (const RouteResult& route : solution.routes) {
        CHECK_FALSE(route.turntable.planning.active);
        for (const Conflict& c : route.turntable.clearance.conflicts) conflict_with_blocker |= c.obstacle_name == "Blocker";
    }
    CHECK(conflict_with_blocker);
    CHECK(report_table(solution).find("paths:") == std::string::npos);
}

TEST_CASE("the demo's paths are already clear: every one is direct and unchanged by planning") {
    const Scene scene = load_project(kDemo).scene;
    Scene plain = scene;
    plain.solver.avoid_barriers = false;
    const Solution planned = solve(scene), unplanned = solve(plain);
    REQUIRE(planned.routes.size() == unplanned.routes.size());
    for (std::size_t r = 0; r < planned.routes.size(); ++r) {
        CHECK(planned.routes[r].turntable.planning.status == PlanStatus::Direct);
        CHECK(planned.routes[r].reverse.planning.status == PlanStatus::Direct);
        CHECK(planned.routes[r].turntable.length_m == unplanned.routes[r].turntable.length_m);
        CHECK(planned.routes[r].reverse.length_m == unplanned.routes[r].reverse.length_m);
    }
    CHECK(planned.annual.time_h == unplanned.annual.time_h);
}

TEST_CASE("a dump in a room whose door is narrower than the body: no clear path, and the gap named") {
    Scene scene = load_project(kDemo).scene;
    scene.site.boundary.reset();
    scene.routes.clear();
    scene.pairs = {{"West", {-200, 0, 0}, {-200, -20, kPi}}};
    scene.dumps = {{"Pocket", {0, 0, kHalfPi}}};
    // Walls round the dump, the west one split by a door 9.1 m wide; the body
    // with its margin both sides needs 7.6 + 2 x 1 = 9.6 m.
    scene.barriers = {box("North wall", -46, 40, 46, 46), box("South wall", -46, -46, 46, -40),
                      box("East wall", 40, -40, 46, 40), box("West wall north", -46, 4.55, -40, 40),
                      box("West wall south", -46, -40, -40, -4.55)};
    const Solution solution = solve(scene);
    REQUIRE(solution.routes.size() == 1);
    const RouteResult& route = solution.routes[0];
    CHECK(route.error.find("no clear path from West entry to ") != std::string::npos);
    CHECK(route.error.find("the gap between West wall north and West wall south is 9.1 m, the body needs 9.6 m") !=
          std::string::npos);
    // No figures, and no path that touches a wall.
    CHECK(route.turntable.sections.empty());
    CHECK(route.reverse.sections.empty());
    // Each variant says why it has none, in the table too.
    CHECK(route.turntable.error.find("no clear path from West entry to Pocket") != std::string::npos);
    CHECK(route.reverse.error.find("no clear path from West entry to ") != std::string::npos);
    const std::string table = report_table(solution);
    CHECK(table.find("  turntable: " + route.turntable.error) != std::string::npos);
    CHECK(table.find("  reverse: " + route.reverse.error) != std::string::npos);
    CHECK(table.find("over no route: none has a saving") != std::string::npos);

    // Where the plain path is stopped, for the canvas to mark: its first
    // conflict names a wall, and the body there (placed along the plain
    // trip by the oracle's own stepping, measured by its own geometry) is
    // within the margin of that wall.
    const BodyShape body = body_shape(scene.truck);
    for (const VariantResult* v : {&route.turntable, &route.reverse}) {
        REQUIRE_FALSE(v->planning.plain_conflicts.empty());
        const Conflict& first = v->planning.plain_conflicts.front();
        CAPTURE(first.obstacle_name);
        REQUIRE(first.obstacle >= 0);
        CHECK(first.obstacle_name.find("wall") != std::string::npos);
        double start_m = 0.0;
        for (int k = 0; k < first.section; ++k) start_m += v->planning.plain[static_cast<std::size_t>(k)].length_m();
        const Pose at = test::pose_along(v->planning.plain[static_cast<std::size_t>(first.section)], first.along_m - start_m);
        const double gap_m = test::static_distance(test::body_at(at, body.front_m, body.rear_m, body.half_width_m),
                                                   scene.barriers[static_cast<std::size_t>(first.obstacle)].vertices);
        CHECK(gap_m <= scene.truck.clearance_m + 1e-6);
    }
}

TEST_CASE("avoid_barriers reads true, false and null, and refuses anything else") {
    const std::string base = R"({"haulpath_project": 1, "pairs": [], "dumps": [], "solver": {"avoid_barriers": VALUE}})";
    const auto with = [&](const std::string& value) {
        std::string text = base;
        text.replace(text.find("VALUE"), 5, value);
        return text;
    };
    CHECK(parse_project(with("false"), "p.json", ".").scene.solver.avoid_barriers == std::optional<bool>(false));
    CHECK(parse_project(with("true"), "p.json", ".").scene.solver.avoid_barriers == std::optional<bool>(true));
    CHECK_FALSE(parse_project(with("null"), "p.json", ".").scene.solver.avoid_barriers.has_value());
    CHECK_THROWS_WITH_AS(parse_project(with("\"yes\""), "p.json", "."),
                         "p.json: /solver/avoid_barriers: expected true, false or null, got \"yes\"", ProjectError);
    // Saved and read back alike.
    Scene scene;
    scene.solver.avoid_barriers = false;
    CHECK(parse_project(serialize_project(scene), "p.json", ".").scene.solver.avoid_barriers == std::optional<bool>(false));
}

TEST_CASE("a point placed far outside the boundary, or on a barrier, is said to be so, and the route keeps its figures") {
    Scene scene = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    REQUIRE(scene.site.boundary);
    // 1,000 km east of the pad: beyond the boundary's east edge by the entry's
    // distance from it, worked here from the boundary's vertices.
    scene.pairs[0].entry.x_m = 1.0e6;
    double east_m = -INFINITY;
    for (Vec2 v : *scene.site.boundary) east_m = std::max(east_m, v.x_m);
    const Solution far = solve(scene);
    // What the user placed stands: a finding, not a route with no path.
    for (const RouteResult& route : far.routes) {
        if (route.pair != scene.pairs[0].name) continue;
        CAPTURE(route.dump);
        CHECK(route.error == "");
        for (const VariantResult* v : {&route.turntable, &route.reverse}) {
            CHECK(v->solved());
            CHECK(v->time_s > 0.0);
            REQUIRE(v->planning.placed_not_clear.size() == 1);
            // Its conflict: out of the boundary from the trip's start.
            REQUIRE_FALSE(v->clearance.conflicts.empty());
            CHECK(v->clearance.conflicts.front().obstacle == kBoundary);
            CHECK(v->clearance.conflicts.front().overlapping);
            CHECK(v->clearance.conflicts.front().along_m == doctest::Approx(0.0).epsilon(1e-9));
        }
    }
    const std::string words = far.routes[0].turntable.planning.placed_not_clear[0];
    const std::string beyond = "the body at " + scene.pairs[0].name + " entry is outside the boundary, ";
    REQUIRE(words.rfind(beyond, 0) == 0);
    CHECK(words.find(" m beyond it") != std::string::npos);
    CHECK(words.find("within") == std::string::npos);
    // The distance it gives, to the decimal shown: no nearer than the east
    // edge's farthest reach, no farther than the nearest vertex.
    const double said_m = std::stod(words.substr(beyond.size()));
    double vertex_m = INFINITY;
    for (Vec2 v : *scene.site.boundary) vertex_m = std::min(vertex_m, norm(scene.pairs[0].entry.position() - v));
    CHECK(said_m >= 1.0e6 - east_m - 0.05);
    CHECK(said_m <= vertex_m + 0.05);
    // Said in the table, and in the JSON.
    CHECK(report_table(far).find("placed where not clear: " + words) != std::string::npos);
    CHECK(nlohmann::json::parse(report_json(far)).at("routes").at(0).at("turntable").at("planning").at(
              "placed_not_clear") == nlohmann::json::array({words}));

    // On a barrier: the body overlaps it, and the route's time is its own.
    Scene on = load_project(std::string(HAULPATH_ASSETS_DIR) + "/demo/demo.json").scene;
    Vec2 middle{0.0, 0.0};
    for (Vec2 v : on.barriers[0].vertices) middle = middle + (1.0 / on.barriers[0].vertices.size()) * v;
    on.pairs[0].entry.x_m = middle.x_m;
    on.pairs[0].entry.y_m = middle.y_m;
    const Solution inside = solve(on);
    const RouteResult& route = inside.routes[0];
    CHECK(route.error == "");
    REQUIRE(route.turntable.planning.placed_not_clear.size() == 1);
    CHECK(route.turntable.planning.placed_not_clear[0] ==
          "the body at " + on.pairs[0].name + " entry overlaps " + on.barriers[0].name);
    REQUIRE_FALSE(route.turntable.clearance.conflicts.empty());
    CHECK(route.turntable.clearance.conflicts.front().obstacle == 0);
    CHECK(route.turntable.clearance.conflicts.front().overlapping);
}
