// Per-query cost of the geometry that runs every frame, on seeded random pose
// pairs at crusher-pad distances. With
// Debian's libompl-dev installed, OMPL's DubinsStateSpace::distance runs on the
// same queries for comparison.
#include <benchmark/benchmark.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "haulpath/curves/dubins.h"
#include "haulpath/curves/one_cusp.h"
#include "haulpath/approach/turntable_entry.h"

#ifdef HAULPATH_HAVE_OMPL
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#endif

using namespace haulpath;

namespace {

struct Query {
    Pose from, to;
    double r;
};

// One radius for all, since an OMPL space has one, so both answer the same questions.
std::vector<Query> queries() {
    std::vector<Query> out;
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> xy(-150.0, 150.0), th(0.0, kTwoPi);
    for (int i = 0; i < 4096; ++i) out.push_back({{xy(rng), xy(rng), th(rng)}, {xy(rng), xy(rng), th(rng)}, 28.4});
    return out;
}

const std::vector<Query>& the_queries() {
    static const std::vector<Query> q = queries();
    return q;
}

void BM_DubinsShortestAll(benchmark::State& state) {
    const std::vector<Query>& q = the_queries();
    size_t i = 0;
    for (auto _ : state) {
        const Query& x = q[i++ & 4095];
        benchmark::DoNotOptimize(dubins_shortest_length_m(x.from, x.to, x.r, WordSet::All));
    }
}
BENCHMARK(BM_DubinsShortestAll);

void BM_DubinsShortestPaper(benchmark::State& state) {
    const std::vector<Query>& q = the_queries();
    size_t i = 0;
    for (auto _ : state) {
        const Query& x = q[i++ & 4095];
        benchmark::DoNotOptimize(dubins_shortest_length_m(x.from, x.to, x.r, WordSet::Paper));
    }
}
BENCHMARK(BM_DubinsShortestPaper);

void BM_TurntableEntryPaper(benchmark::State& state) {
    const std::vector<Query>& q = the_queries();
    size_t i = 0;
    for (auto _ : state) {
        const Query& x = q[i++ & 4095];
        benchmark::DoNotOptimize(turntable_entry_paper(x.from, x.to, x.r, WordSet::All).path.segments.size());
    }
}
BENCHMARK(BM_TurntableEntryPaper);

void BM_ReverseApproachPaper(benchmark::State& state) {
    const std::vector<Query>& q = the_queries();
    size_t i = 0;
    for (auto _ : state) {
        const Query& x = q[i++ & 4095];
        benchmark::DoNotOptimize(reverse_approach_paper(x.from, x.to, x.r, WordSet::All).reverse_point.x_m);
    }
}
BENCHMARK(BM_ReverseApproachPaper);

#ifdef HAULPATH_HAVE_OMPL
void BM_OmplDubinsDistance(benchmark::State& state) {
    namespace ob = ompl::base;
    auto space = std::make_shared<ob::DubinsStateSpace>(28.4);
    const std::vector<Query>& q = the_queries();
    std::vector<ob::State*> from, to;
    for (const Query& x : q) {
        ob::State* a = space->allocState();
        ob::State* b = space->allocState();
        auto* sa = a->as<ob::SE2StateSpace::StateType>();
        auto* sb = b->as<ob::SE2StateSpace::StateType>();
        sa->setXY(x.from.x_m, x.from.y_m);
        sa->setYaw(x.from.heading_rad);
        sb->setXY(x.to.x_m, x.to.y_m);
        sb->setYaw(x.to.heading_rad);
        from.push_back(a);
        to.push_back(b);
    }
    size_t i = 0;
    for (auto _ : state) {
        const size_t k = i++ & 4095;
        benchmark::DoNotOptimize(space->distance(from[k], to[k]));
    }
    for (size_t k = 0; k < from.size(); ++k) {
        space->freeState(from[k]);
        space->freeState(to[k]);
    }
}
BENCHMARK(BM_OmplDubinsDistance);
#endif

}  // namespace
