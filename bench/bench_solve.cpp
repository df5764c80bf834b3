// Whole-scene solves: what every frame of the app pays while a handle moves.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "haulpath/io/project_file.h"
#include "haulpath/scene/solve.h"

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
