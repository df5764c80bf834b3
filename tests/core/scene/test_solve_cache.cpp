// SolveCache gives what solve() gives, and solves again only the routes whose
// inputs an edit changed.
#include <string>

#include "haulpath/scene/scene_edits.h"
#include "haulpath/scene/solve.h"
#include "haulpath/scene/solve_cache.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

Scene grid_scene(int pairs, int dumps) {
    Scene scene;
    for (int p = 0; p < pairs; ++p) {
        EntryExitPair pair;
        pair.name = "P" + std::to_string(p);
        pair.entry = {-300.0 + 40.0 * p, -200.0, heading_from_bearing_rad(20.0 * p)};
        pair.exit = {-280.0 + 40.0 * p, -220.0, heading_from_bearing_rad(180.0 + 15.0 * p)};
        scene.pairs.push_back(pair);
    }
    for (int d = 0; d < dumps; ++d) {
        DumpPoint dump;
        dump.name = "D" + std::to_string(d);
        dump.pose = {30.0 * d, 10.0 * d, heading_from_bearing_rad(90.0 * d)};
        scene.dumps.push_back(dump);
    }
    return scene;
}

// Field by field: the cache must hand back exactly what a fresh solve computes.
void check_same(const Solution& a, const Solution& b) {
    REQUIRE(a.routes.size() == b.routes.size());
    for (std::size_t i = 0; i < a.routes.size(); ++i) {
        const RouteResult& x = a.routes[i];
        const RouteResult& y = b.routes[i];
        CAPTURE(x.pair + " -> " + x.dump);
        CHECK(x.pair == y.pair);
        CHECK(x.dump == y.dump);
        CHECK(x.error == y.error);
        CHECK(x.trip_share == y.trip_share);
        for (auto [u, v] : {std::pair{&x.turntable, &y.turntable}, std::pair{&x.reverse, &y.reverse}}) {
            CHECK(u->form == v->form);
            CHECK(u->rule == v->rule);
            CHECK(u->length_m == v->length_m);
            CHECK(u->time_s == v->time_s);
            CHECK(u->fuel_l == v->fuel_l);
            CHECK(u->cost == v->cost);
            CHECK(u->reverse_point == v->reverse_point);
        }
    }
    CHECK(a.annual.time_h == b.annual.time_h);
    CHECK(a.annual.cost == b.annual.cost);
    CHECK(a.currency == b.currency);
}

}  // namespace

TEST_CASE("the cache gives solve()'s figures, and re-solves only the routes an edit touches") {
    Scene scene = grid_scene(4, 3);
    SolveCache cache;
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 12);

    // Nothing changed: nothing solved.
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 0);

    // A dump moved: its four routes, one per pair.
    scene.dumps[1].pose.x_m += 7.0;
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 4);

    // A pair's exit turned: its three routes.
    scene.pairs[2].exit.heading_rad += 0.3;
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 3);

    // A waypoint on one route, then a pinned reverse point on another.
    insert_waypoint(scene, "P0", "D2", WaypointList::Outbound, 0, {-100.0, -150.0, 1.0});
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 1);
    scene.route_settings_for_edit("P3", "D0").reverse_point = Pose{-20.0, -40.0, 0.5};
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 1);

    // A parameter every route depends on: all of them.
    scene.truck.turning_radius_m = 24.0;
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 12);
    scene.solver.reverse_point = ReversePointRule::Paper;
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 12);

    // The trip mix changes only the annual line: the shares are the route's own input.
    scene.operations.trips_per_shift = 50.0;
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 0);
}

TEST_CASE("renamed, deleted and added pairs and dumps keep the cache in step") {
    Scene scene = grid_scene(3, 2);
    SolveCache cache;
    cache.solve(scene);
    REQUIRE(rename_pair(scene, 1, "North"));
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 2);
    REQUIRE(delete_dump(scene, 0));
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 0);
    add_dump(scene, {50.0, 50.0});
    check_same(cache.solve(scene), solve(scene));
    CHECK(cache.last_solved_count() == 3);
    // Two pairs of one name (an edit in progress can make them): both solved, both shown.
    scene.pairs[2].name = "North";
    check_same(cache.solve(scene), solve(scene));
}

TEST_CASE("random edits: the cache never drifts from a fresh solve") {
    Rng rng(7);
    Scene scene = grid_scene(3, 3);
    SolveCache cache;
    for (int step = 0; step < 200; ++step) {
        const int what = static_cast<int>(rng.uniform(0.0, 6.0));
        if (what == 0) scene.dumps[static_cast<int>(rng.uniform(0, 3))].pose = rng.pose(150.0);
        if (what == 1) scene.pairs[static_cast<int>(rng.uniform(0, 3))].entry = rng.pose(300.0);
        if (what == 2) scene.truck.max_reverse_speed_kmh = rng.uniform(1.0, 8.0);
        if (what == 3) scene.solver.min_reverse_straight_m = rng.uniform(0.0, 40.0);
        if (what == 4) scene.route_settings_for_edit("P1", "D1").trip_share = rng.uniform(0.0, 3.0);
        if (what == 5) scene.solver.turntable_entry = rng.uniform(0.0, 1.0) < 0.5 ? TurntableEntryRule::Paper
                                                                                  : TurntableEntryRule::Exact;
        check_same(cache.solve(scene), solve(scene));
    }
}
