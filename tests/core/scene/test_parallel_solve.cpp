// Routes solved on every core, and their crossings found pair by pair on
// every core, give exactly what one thread gives: the reports are compared
// byte for byte. And an editor's solves (SolveCache, with its memo of
// crossings) give what a fresh solve gives, crossings included, while
// looking again only at the pairs of routes an edit moved.
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "busy_site.h"
#include "haulpath/report/results_json.h"
#include "haulpath/scene/deadline.h"
#include "haulpath/scene/parallel_for.h"
#include "haulpath/scene/scene_edits.h"
#include "haulpath/scene/solve.h"
#include "haulpath/scene/solve_cache.h"
#include "sweep.h"
#include "test_files.h"
#include "test_support.h"

using namespace haulpath;
using namespace haulpath::test;

namespace {

// Restores the default thread count when a case ends, however it ends.
struct ThreadCount {
    explicit ThreadCount(int threads) { set_worker_threads(threads); }
    ~ThreadCount() { set_worker_threads(0); }
};

std::string json_with_threads(const Scene& scene, int threads) {
    const ThreadCount count(threads);
    return report_json(solve(scene));
}

}  // namespace

TEST_CASE("parallel_for does every item once, on as many threads as asked, and hands on an item's exception") {
    for (int threads : {1, 2, 7}) {
        const ThreadCount count(threads);
        CHECK(worker_threads() == threads);
        std::vector<std::atomic<int>> done(1000);
        parallel_for(done.size(), [&](std::size_t i) { ++done[i]; });
        for (const std::atomic<int>& d : done) CHECK(d.load() == 1);
        CHECK_THROWS_WITH(parallel_for(100,
                                       [](std::size_t i) {
                                           if (i == 37) throw std::runtime_error("item 37 failed");
                                       }),
                          "item 37 failed");
    }
    parallel_for(0, [](std::size_t) { FAIL("no items, no calls"); });
    set_worker_threads(100000);
    CHECK(worker_threads() == kMaxWorkerThreads);
    set_worker_threads(0);
    CHECK(worker_threads() >= 1);
}

TEST_CASE("the demo and a busy pad solve to the same bytes on 1, 2 and 5 threads") {
    const Scene demo = load_project(kDemo).scene;
    const std::string one = json_with_threads(demo, 1);
    CHECK(json_with_threads(demo, 2) == one);
    CHECK(json_with_threads(demo, 5) == one);

    // 12 pairs x 5 dumps through the demo's berms: planned paths, crossings
    // and side-by-side stretches in numbers.
    const Scene busy = busy_site(kDemo, 12, 5);
    const Solution solution = solve(busy);
    REQUIRE(solution.routes.size() == 60);
    for (const RouteResult& r : solution.routes) {
        CAPTURE(r.pair);
        CAPTURE(r.dump);
        CHECK(r.error == "");
    }
    CHECK(solution.turntable_crossings.crossings.size() > 100);
    CHECK(solution.reverse_crossings.side_by_side > 10);
    const std::string busy_one = json_with_threads(busy, 1);
    CHECK(json_with_threads(busy, 2) == busy_one);
    CHECK(json_with_threads(busy, 5) == busy_one);
}

TEST_CASE("an editor's solves keep the crossings of a fresh solve, looking again only at the pairs an edit moved") {
    Scene scene = busy_site(kDemo, 8, 4);
    const std::size_t routes = scene.pairs.size() * scene.dumps.size();
    const std::size_t all_pairs = routes * (routes - 1) / 2;
    SolveCache cache;
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));

    // A dump moved: its 8 routes are solved again, and only pairs with one of
    // them (at most 8 x 31 - 28 of the 496, per variant) are looked at.
    scene.dumps[1].pose.x_m += 0.5;
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
    CHECK(cache.last_solved_count() == 8);
    CHECK(cache.last_crossing_pairs_count() > 0);
    CHECK(cache.last_crossing_pairs_count() <= 2 * (8 * (routes - 1) - 28));

    // Nothing changed: nothing looked at again.
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
    CHECK(cache.last_crossing_pairs_count() == 0);

    // A change to the rules crossings are found by: every pair again.
    scene.solver.min_crossing_angle_deg = 45.0;
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
    CHECK(cache.last_crossing_pairs_count() > 0);
    CHECK(cache.last_crossing_pairs_count() <= 2 * all_pairs);

    // Renamed, deleted, added, reordered: the routes' order changes, and the
    // memo must not hand a pair's findings to two other routes.
    REQUIRE(rename_pair(scene, 2, "North"));
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
    REQUIRE(delete_dump(scene, 0));
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
    add_dump(scene, {20.0, 70.0});
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
    std::swap(scene.pairs[0], scene.pairs[3]);
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
    // Two routes of one name (an edit in progress can make them).
    scene.pairs[4].name = scene.pairs[5].name;
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
}

TEST_CASE("random drags on a busy pad: the editor's crossings never drift from a fresh solve" * kSweep) {
    Rng rng(11);
    Scene scene = busy_site(kDemo, 6, 4);
    SolveCache cache;
    for (int step = 0; step < 40; ++step) {
        const int what = static_cast<int>(rng.uniform(0.0, 3.0));
        const int d = static_cast<int>(rng.uniform(0.0, 4.0)), p = static_cast<int>(rng.uniform(0.0, 6.0));
        if (what == 0) scene.dumps[d].pose.x_m += rng.uniform(-3.0, 3.0);
        if (what == 1) scene.dumps[d].pose.heading_rad += rng.uniform(-0.2, 0.2);
        if (what == 2) scene.pairs[p].entry.y_m += rng.uniform(-1.0, 1.0);
        CAPTURE(step);
        CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
    }
}

TEST_CASE("a solve spread over calls by a deadline shows no route until all have one, lets edited ones catch up, and ends as a fresh solve") {
    // 15 pairs x 15 dumps: more routes than an editor solves on one frame.
    Scene scene = busy_site(kDemo, 15, 15);
    const std::size_t routes = scene.pairs.size() * scene.dumps.size();
    REQUIRE(routes > kRoutesSolvedWhole);
    SolveCache cache;
    const Deadline gone{};  // long passed: each call does the least it may
    int calls = 0;
    std::size_t pending_before = routes + 1;
    while (cache.solve(scene, &gone).routes.empty()) {
        ++calls;
        REQUIRE(calls < 10000);
        CHECK(cache.routes_total() == routes);
        CHECK(cache.routes_pending() > 0);
        CHECK(cache.routes_pending() < pending_before);  // every call gets on
        pending_before = cache.routes_pending();
        if (calls == 20) scene.dumps[2].pose.x_m += 1.0;  // an edit half-way
    }
    CHECK(calls > 1);
    CHECK(cache.routes_pending() == 0);
    // Then the crossings, what 5 ms allow a call; the lists in between hold
    // only pairs a fresh solve has too.
    const Solution fresh = solve(scene);
    std::size_t pairs_before = ~std::size_t{0};
    bool partial_seen = false;
    while (cache.pending()) {
        REQUIRE(++calls < 10000);
        const Deadline soon = Deadline::after_s(0.005);
        const Solution& now = cache.solve(scene, &soon);
        if (!cache.pending()) break;
        partial_seen = true;
        const bool whole = now.turntable_crossings.complete() && now.reverse_crossings.complete();
        CHECK_FALSE(whole);
        CHECK(now.turntable_crossings.crossings.size() <= fresh.turntable_crossings.crossings.size());
        CHECK(cache.crossing_pairs_pending() < pairs_before);
        pairs_before = cache.crossing_pairs_pending();
    }
    CHECK(partial_seen);
    CHECK(cache.solve(scene, &gone).turntable_crossings.complete());
    CHECK(report_json(cache.solve(scene, &gone)) == report_json(fresh));

    // A drag's routes are solved over the calls after it, at least a route a
    // thread each, longest behind first; until then each shows its result
    // from before, and the crossings stand as they were, with the routes
    // solved again since marked. Then the crossings follow, and the whole is a fresh solve.
    const Solution before = cache.solve(scene, &gone);
    const int dragged = 4;
    scene.dumps[dragged].pose.x_m += 0.5;
    std::size_t behind_before = scene.pairs.size() + 1;
    for (bool first = true;; first = false) {
        REQUIRE(++calls < 20000);
        const Solution& now = cache.solve(scene, &gone);
        REQUIRE(now.routes.size() == routes);
        CHECK(cache.routes_pending() == 0);
        if (first) CHECK(cache.last_solved_count() == static_cast<std::size_t>(worker_threads()));
        CHECK(cache.routes_behind() < behind_before);
        behind_before = cache.routes_behind();
        std::size_t behind = 0;
        for (std::size_t r = 0; r < routes; ++r) {
            const bool dumps_route = static_cast<int>(r % scene.dumps.size()) == dragged;
            REQUIRE_FALSE(now.routes[r].turntable.sections.empty());
            const Vec2 reached = now.routes[r].turntable.sections.front().path.end_pose().position();
            const bool solved_again = dumps_route && norm(reached - scene.dumps[dragged].pose.position()) <= 1e-9;
            if (dumps_route && !solved_again) {
                // Not yet solved again: the path it had, to the dump as it was.
                ++behind;
                CHECK(now.routes[r].turntable.length_m == before.routes[r].turntable.length_m);
            }
            if (!dumps_route) CHECK(now.routes[r].turntable.length_m == before.routes[r].turntable.length_m);
            // The lists' findings stand for the paths shown as they were.
            if (cache.routes_behind() == 0) continue;
            CHECK(now.turntable_crossings.route_current(static_cast<int>(r)) == !solved_again);
        }
        CHECK(behind == cache.routes_behind());
        if (cache.routes_behind() == 0) break;
        CHECK_FALSE(now.turntable_crossings.complete());
        CHECK(now.turntable_crossings.crossings.size() == before.turntable_crossings.crossings.size());
    }
    while (cache.pending()) {
        REQUIRE(++calls < 20000);
        const Deadline soon = Deadline::after_s(0.005);
        cache.solve(scene, &soon);
    }
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));

    // A change every route depends on but no path does (a cost rate): all
    // routes solved again over calls, then the crossings kept whole.
    // Every route is behind then, and shown as it was until solved again.
    scene.costs.per_litre_fuel *= 1.1;
    CHECK(cache.solve(scene, &gone).routes.size() == routes);
    CHECK(cache.routes_behind() == routes - cache.last_solved_count());
    while (cache.routes_behind() > 0) {
        REQUIRE(++calls < 30000);
        CHECK(cache.solve(scene, &gone).routes.size() == routes);
    }
    CHECK_FALSE(cache.pending());
    CHECK(report_json(cache.solve(scene, &gone)) == report_json(solve(scene)));
}

TEST_CASE("a drag that goes on brings each of its routes up to date in turn, never leaving one far behind") {
    Scene scene = busy_site(kDemo, 15, 4);
    const std::size_t dumps = scene.dumps.size();
    SolveCache cache;
    cache.solve(scene);
    const Deadline gone{};
    const ThreadCount two(2);
    // Each call moves the dump again and solves two of its 15 routes: the
    // path each shows ends where the dump was at most 8 calls before.
    const int dragged = 1;
    std::vector<Vec2> dump_at;
    for (int call = 0; call < 40; ++call) {
        scene.dumps[dragged].pose.x_m += 0.05;
        dump_at.push_back(scene.dumps[dragged].pose.position());
        const Solution& now = cache.solve(scene, &gone);
        REQUIRE(now.routes.size() == scene.pairs.size() * dumps);
        CHECK(cache.last_solved_count() == 2);
        for (std::size_t p = 0; p < scene.pairs.size(); ++p) {
            REQUIRE_FALSE(now.routes[p * dumps + dragged].turntable.sections.empty());
            const Vec2 reached = now.routes[p * dumps + dragged].turntable.sections.front().path.end_pose().position();
            int age = -1;
            for (int k = call; k >= 0 && age < 0; --k)
                if (norm(reached - dump_at[static_cast<std::size_t>(k)]) < 1e-9) age = call - k;
            CAPTURE(call);
            CAPTURE(p);
            if (call >= 8) {
                CHECK(age >= 0);
                CHECK(age <= 8);
            }
        }
    }
    // Let go: the calls after catch up, and the whole is a fresh solve.
    while (cache.pending()) cache.solve(scene, &gone);
    CHECK(report_json(cache.solve(scene)) == report_json(solve(scene)));
}
