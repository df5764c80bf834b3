// Whole-scene solves: what every frame of the app pays while a handle moves.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "busy_site.h"
#include "haulpath/io/project_file.h"
#include "haulpath/scene/deadline.h"
#include "haulpath/scene/parallel_for.h"
#include "haulpath/scene/solve.h"
#include "haulpath/scene/solve_cache.h"

using namespace haulpath;

namespace {

void BM_SolveDemo(benchmark::State& state) {
    const Scene scene = load_project(HAULPATH_DEMO_PROJECT).scene;
    for (auto _ : state) benchmark::DoNotOptimize(solve(scene).annual.cost);
}
BENCHMARK(BM_SolveDemo)->Unit(benchmark::kMicrosecond);

// 20 pairs x 10 dumps, three waypoints in each route (one per section).
Scene generated_scene() {
    Scene scene;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> far(-400.0, 400.0), near(-60.0, 60.0), th(0.0, kTwoPi);
    auto pose = [&](std::uniform_real_distribution<double>& d) { return Pose{d(rng), d(rng), th(rng)}; };
    for (int i = 0; i < 20; ++i) scene.pairs.push_back({"P" + std::to_string(i), pose(far), pose(far)});
    for (int j = 0; j < 10; ++j) scene.dumps.push_back({"D" + std::to_string(j), pose(near)});
    for (const EntryExitPair& p : scene.pairs)
        for (const DumpPoint& d : scene.dumps) {
            RouteSettings& rs = scene.route_settings_for_edit(p.name, d.name);
            rs.waypoints.inbound_turntable = {pose(far)};
            rs.waypoints.inbound_reverse = {pose(far)};
            rs.waypoints.outbound = {pose(far)};
        }
    return scene;
}

void BM_SolveGenerated20x10x3(benchmark::State& state) {
    const Scene scene = generated_scene();
    for (auto _ : state) benchmark::DoNotOptimize(solve(scene).annual.cost);
}
BENCHMARK(BM_SolveGenerated20x10x3)->Unit(benchmark::kMillisecond);

}  // namespace

// The thousand-route site (tests/support/busy_site.h): 50 pairs through the
// demo's gaps to 20 dumps round its crusher. Every route and both variants'
// crossings, on every core and on one.
void BM_SolveBusyPad50x20(benchmark::State& state) {
    const Scene scene = haulpath::test::busy_site(HAULPATH_DEMO_PROJECT, 50, 20);
    set_worker_threads(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(solve(scene).turntable_crossings.crossings.size());
    set_worker_threads(0);
}
BENCHMARK(BM_SolveBusyPad50x20)->Arg(0)->Arg(1)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// The routes alone, without crossings.
void BM_SolveFiguresBusyPad50x20(benchmark::State& state) {
    const Scene scene = haulpath::test::busy_site(HAULPATH_DEMO_PROJECT, 50, 20);
    for (auto _ : state) benchmark::DoNotOptimize(solve_figures(scene).annual.cost);
}
BENCHMARK(BM_SolveFiguresBusyPad50x20)->Unit(benchmark::kMillisecond)->UseRealTime();

// A drag of one dump as the editor solves it (SolveCache): that dump's 50
// routes again, and the crossings of the pairs they are in.
// With a deadline (in ms; 0 for none), as the app's frames solve: the routes
// the deadline leaves keep their paths from before for a later call, and the
// crossings wait until none is left (routes_solved: a call's, on average).
void BM_DragDumpBusyPad50x20(benchmark::State& state) {
    Scene scene = haulpath::test::busy_site(HAULPATH_DEMO_PROJECT, 50, 20);
    SolveCache cache;
    cache.solve(scene);
    const double deadline_s = 1e-3 * static_cast<double>(state.range(0));
    double step_m = 0.25;
    double solved = 0.0;
    for (auto _ : state) {
        scene.dumps[3].pose.x_m += step_m;
        step_m = -step_m;
        const Deadline deadline = Deadline::after_s(deadline_s);
        benchmark::DoNotOptimize(cache.solve(scene, deadline_s > 0.0 ? &deadline : nullptr).annual.cost);
        solved += static_cast<double>(cache.last_solved_count());
    }
    state.counters["routes_solved"] = benchmark::Counter(solved, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_DragDumpBusyPad50x20)->Arg(0)->Arg(25)->ArgName("deadline_ms")->Unit(benchmark::kMillisecond)->UseRealTime();

// What an editor's solve costs when nothing changed since the last one: the
// routes' comparison and the crossings' lists put together again. A frame
// that goes on with a spread solve pays it before any new work.
void BM_SolveUnchangedBusyPad50x20(benchmark::State& state) {
    const Scene scene = haulpath::test::busy_site(HAULPATH_DEMO_PROJECT, 50, 20);
    SolveCache cache;
    cache.solve(scene);
    for (auto _ : state) benchmark::DoNotOptimize(cache.solve(scene).annual.cost);
}
BENCHMARK(BM_SolveUnchangedBusyPad50x20)->Unit(benchmark::kMillisecond)->UseRealTime();
