// The approaches beyond the paper's rules, per query on the same kind of seeded
// pose pairs as bench_dubins: the exact turntable entry, and the reverse point
// search (`fastest`, `cheapest`) that runs for every route on every frame, and
// the bearing of a reverse point being dragged.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "haulpath/approach/reverse_heading.h"
#include "haulpath/approach/reverse_rule.h"
#include "haulpath/approach/turntable_entry.h"
#include "haulpath/scene/scene.h"

using namespace haulpath;

namespace {

struct Query {
    Pose from, dump;
};

// Entries up to 150 m from the dump in each direction, a crusher pad's scale.
const std::vector<Query>& the_queries() {
    static const std::vector<Query> queries = [] {
        std::vector<Query> out;
        std::mt19937_64 rng(2024);
        std::uniform_real_distribution<double> xy(-150.0, 150.0), th(0.0, kTwoPi);
        for (int i = 0; i < 4096; ++i) out.push_back({{xy(rng), xy(rng), th(rng)}, {xy(rng), xy(rng), th(rng)}});
        return out;
    }();
    return queries;
}

void BM_TurntableEntryExact(benchmark::State& state) {
    const std::vector<Query>& q = the_queries();
    size_t i = 0;
    for (auto _ : state) {
        const Query& x = q[i++ & 4095];
        benchmark::DoNotOptimize(turntable_entry_exact(x.from, x.dump, 28.4, WordSet::All).path.segments.size());
    }
}
BENCHMARK(BM_TurntableEntryExact);

void reverse_rule(benchmark::State& state, ReversePointRule rule) {
    Scene scene;
    scene.solver.reverse_point = rule;
    const std::vector<Query>& q = the_queries();
    size_t i = 0;
    for (auto _ : state) {
        const Query& x = q[i++ & 4095];
        benchmark::DoNotOptimize(choose_reverse_point(x.from, x.dump, scene.truck, scene.costs, scene.solver, 0.0).approach.reverse_point.x_m);
    }
}

void BM_ReversePointFastest(benchmark::State& state) { reverse_rule(state, ReversePointRule::Fastest); }
BENCHMARK(BM_ReversePointFastest)->Unit(benchmark::kMicrosecond);

void BM_ReversePointCheapest(benchmark::State& state) { reverse_rule(state, ReversePointRule::Cheapest); }
BENCHMARK(BM_ReversePointCheapest)->Unit(benchmark::kMicrosecond);

void BM_ReversePointPaper(benchmark::State& state) { reverse_rule(state, ReversePointRule::Paper); }
BENCHMARK(BM_ReversePointPaper)->Unit(benchmark::kMicrosecond);

}  // namespace

// The bearing a dragged reverse point takes on each frame of the drag
// (reverse_heading_at): the same queries' entries and dumps, with the point
// 40 m ahead of the dump and a random 0 to 60 m to its side, where an arc
// and the straight reach it or the scan of bearings takes over.
void BM_ReverseHeadingAtDraggedPoint(benchmark::State& state) {
    Scene scene;
    const std::vector<Query>& q = the_queries();
    std::vector<Vec2> points;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> side(-60.0, 60.0);
    for (const Query& x : q) points.push_back(pose_from_frame(x.dump, Pose{40.0, side(rng), 0.0}).position());
    size_t i = 0;
    for (auto _ : state) {
        const size_t k = i++ & 4095;
        benchmark::DoNotOptimize(
            reverse_heading_at(points[k], q[k].from, q[k].dump, scene.truck, scene.costs, scene.solver, 0.0));
    }
}
BENCHMARK(BM_ReverseHeadingAtDraggedPoint)->Unit(benchmark::kMicrosecond);
