// The reverse manoeuvres a solve's routes check at their dumps, kept for the
// other routes into the same dump: each answer is the clearance check's own,
// a shape at one dump never answers for another, and routes solved through
// the memo are exactly the routes solved without it.
#include <cmath>
#include <vector>

#include "busy_site.h"
#include "haulpath/scene/route.h"
#include "haulpath/site/clearance.h"
#include "haulpath/site/reverse_arc_memo.h"
#include "test_files.h"
#include "test_support.h"

using namespace haulpath;
using haulpath::test::kDemo;

namespace {

// An arc and a straight from `start`, in `gear`.
Path arc_and_straight(const Pose& start, Gear gear, Steer side, double arc_m, double straight_m, double r) {
    Path path;
    path.start = start;
    path.turning_radius_m = r;
    path.push(side, gear, arc_m);
    path.push(Steer::Straight, gear, straight_m);
    return path;
}

}  // namespace

TEST_CASE("a reverse checked through the memo meets what the clearance check says it meets, at every dump") {
    const Scene scene = haulpath::test::busy_site(kDemo, 2, 20);
    const Obstacles obstacles(scene.barriers, scene.site.boundary ? &*scene.site.boundary : nullptr);
    PlanningSite site;
    site.obstacles = &obstacles;
    site.body = body_shape(scene.truck);
    site.margin_m = scene.truck.clearance_m;
    site.turning_radius_m = scene.truck.turning_radius_m;
    const double margin_m = site.effective_margin_m(), r = site.turning_radius_m;
    // Each dump, and a place 30 m east of it facing the same way.
    std::vector<Pose> places;
    for (const DumpPoint& dump : scene.dumps) {
        places.push_back(dump.pose);
        places.push_back({dump.pose.x_m + 30.0, dump.pose.y_m, dump.pose.heading_rad});
    }
    ReverseArcMemo memo;
    int met = 0, clear = 0;
    // Every shape at every place, twice: the second time from the memo.
    for (int pass = 0; pass < 2; ++pass)
        for (const Pose& place : places)
            for (Gear gear : {Gear::Reverse, Gear::Forward})
                for (Steer side : {Steer::Left, Steer::Right})
                    for (double arc_rad : {0.0, 0.5, 1.5, 3.0}) {
                        // The same shape from each place: its answer is that place's.
                        const Path path = arc_and_straight(place, gear, side, arc_rad * r, 40.0, r);
                        const int expected = first_conflict(path, site.body, obstacles, margin_m);
                        CHECK(memo.first_conflict(path, site, margin_m) == expected);
                        if (pass == 0) ++(expected == kNoObstacle ? clear : met);
                    }
    // Round the crusher, some of them run into a barrier and some keep clear.
    CHECK(met > 0);
    CHECK(clear > 0);
}

TEST_CASE("routes solved through one memo of reverse checks are the routes solved without it") {
    const Scene scene = haulpath::test::busy_site(kDemo, 6, 8);
    ReverseArcMemo memo;
    int planned_reverses = 0;
    for (const EntryExitPair& pair : scene.pairs)
        for (const DumpPoint& dump : scene.dumps) {
            CAPTURE(pair.name + " -> " + dump.name);
            const RouteResult plain = solve_route(scene, pair, dump, nullptr);
            const RouteResult through = solve_route(scene, pair, dump, nullptr, nullptr, &memo);
            CHECK(through.error == plain.error);
            for (const auto& [a, b] : {std::pair{&through.turntable, &plain.turntable}, std::pair{&through.reverse, &plain.reverse}}) {
                CHECK(a->time_s == b->time_s);
                CHECK(a->planning.checks == b->planning.checks);
                CHECK(a->planning.no_path == b->planning.no_path);
                REQUIRE(a->sections.size() == b->sections.size());
                for (std::size_t s = 0; s < a->sections.size(); ++s) {
                    CHECK(a->sections[s].path.length_m() == b->sections[s].path.length_m());
                    CHECK(a->sections[s].path.end_pose().x_m == b->sections[s].path.end_pose().x_m);
                    CHECK(a->sections[s].path.end_pose().heading_rad == b->sections[s].path.end_pose().heading_rad);
                }
            }
            if (plain.reverse.planning.status == PlanStatus::Planned) ++planned_reverses;
        }
    // The site makes reverses plan round its barriers.
    CHECK(planned_reverses > 0);
}
