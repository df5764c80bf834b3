// Planning on the sites made to be hard (tests/support/hard_scenes.h), one
// benchmark per route: the route solved alone, both variants, every leg
// planned from nothing (no memo). Its counters say whether both variants were
// found and how many clearance checks they took; the median over the routes
// is the figure docs/benchmarks.md gives.
#include <benchmark/benchmark.h>

#include <string>

#include "hard_scenes.h"
#include "haulpath/scene/solve.h"

using namespace haulpath;

namespace {

Scene one_route(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump) {
    Scene alone = scene;
    alone.pairs = {pair};
    alone.dumps = {dump};
    alone.routes.clear();
    return alone;
}

void BM_HardSceneRoute(benchmark::State& state, const Scene& scene) {
    Solution solution;
    for (auto _ : state) {
        solution = solve(scene);
        benchmark::DoNotOptimize(solution);
    }
    const RouteResult& route = solution.routes.at(0);
    state.counters["found"] = route.turntable.solved() && route.reverse.solved() ? 1 : 0;
    state.counters["checks"] = route.turntable.planning.checks + route.reverse.planning.checks;
}

const bool registered = [] {
    for (const test::HardScene& hard : test::hard_scenes(HAULPATH_DEMO_PROJECT))
        for (const EntryExitPair& pair : hard.scene.pairs)
            for (const DumpPoint& dump : hard.scene.dumps)
                benchmark::RegisterBenchmark(("BM_HardSceneRoute/" + hard.name + "/" + pair.name + "->" + dump.name).c_str(),
                                             BM_HardSceneRoute, one_route(hard.scene, pair, dump))
                    ->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace
