// Crossings between routes (scene/crossings.h): the demo's solved routes in
// each variant, and a generated site of 100 routes; and reducing the demo's.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "haulpath/io/project_file.h"
#include "haulpath/scene/crossings.h"
#include "haulpath/scene/reduce_crossings.h"
#include "haulpath/scene/solve.h"

using namespace haulpath;

namespace {

void BM_CrossingsDemo(benchmark::State& state) {
    const Scene scene = load_project(HAULPATH_DEMO_PROJECT).scene;
    const Solution solution = solve(scene);
    const CrossingVariant variant = state.range(0) == 0 ? CrossingVariant::Turntable : CrossingVariant::Reverse;
    for (auto _ : state) benchmark::DoNotOptimize(route_crossings(scene, solution, variant).crossings.size());
}
BENCHMARK(BM_CrossingsDemo)->ArgName("reverse")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// 10 pairs round a 400 m square and 10 dumps inside it: 100 routes, 4,950 pairs of them.
void BM_CrossingsHundredRoutes(benchmark::State& state) {
    Scene scene;
    for (int i = 0; i < 10; ++i) {
        const double a = kTwoPi * i / 10.0;
        const Pose entry{200.0 * std::cos(a), 200.0 * std::sin(a), a + kPi};
        const Pose exit{210.0 * std::cos(a + 0.05), 210.0 * std::sin(a + 0.05), a};
        scene.pairs.push_back({"P" + std::to_string(i), entry, exit});
        scene.dumps.push_back({"D" + std::to_string(i), {60.0 * std::cos(2.0 * a), 60.0 * std::sin(3.0 * a), a}});
    }
    const Solution solution = solve(scene);
    for (auto _ : state)
        benchmark::DoNotOptimize(route_crossings(scene, solution, CrossingVariant::Turntable).crossings.size());
}
BENCHMARK(BM_CrossingsHundredRoutes)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// Reducing the demo's crossings, as the button and reduce-crossings do.
void BM_ReduceCrossingsDemo(benchmark::State& state) {
    const Scene scene = load_project(HAULPATH_DEMO_PROJECT).scene;
    for (auto _ : state) benchmark::DoNotOptimize(reduce_crossings(scene).changes.size());
}
BENCHMARK(BM_ReduceCrossingsDemo)->Unit(benchmark::kMillisecond);

}  // namespace
