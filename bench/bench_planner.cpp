// Paths round barriers on the crusher pad scene (tests/data/planning): the
// planner's plan_leg on each query and, with Debian's libompl-dev, OMPL's BIT*
// on the same queries with a fixed time budget, side by side. Every path either
// returns is checked again here, densely sampled against the barriers and the
// boundary with a point-in-polygon test of this file's own, so a path that
// clips a corner between its planner's checks shows up as touching samples.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "haulpath/curves/dubins.h"
#include "haulpath/site/clearance.h"
#include "haulpath/site/leg_planner.h"
#include "planning_scene.h"

#ifdef HAULPATH_HAVE_OMPL
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

using namespace haulpath;
using haulpath::test::PlanningQuery;
using haulpath::test::PlanningScene;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The dense re-check's spacing along a path.
constexpr double kVerifyStepM = 0.05;

const PlanningScene& crusher_pad() {
    static const PlanningScene scene = haulpath::test::load_planning_scene(HAULPATH_PLANNING_SCENE);
    return scene;
}

// --- The independent check --------------------------------------------------

// Even-odd crossing test; points on an edge count as inside, so a sample that
// merely touches a barrier is still caught.
bool inside_or_on(Vec2 p, const Polygon& polygon) {
    bool inside = false;
    const size_t n = polygon.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 a = polygon[j], b = polygon[i];
        const Vec2 ab = b - a, ap = p - a;
        const double along = dot(ap, ab), len2 = dot(ab, ab);
        if (cross(ab, ap) == 0.0 && along >= 0.0 && along <= len2) return true;
        if ((a.y_m > p.y_m) != (b.y_m > p.y_m)) {
            const double x_at_y_m = a.x_m + (p.y_m - a.y_m) * ab.x_m / ab.y_m;
            if (p.x_m < x_at_y_m) inside = !inside;
        }
    }
    return inside;
}

double distance_to_outline_m(Vec2 p, const Polygon& polygon) {
    double least_m = INFINITY;
    const size_t n = polygon.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 a = polygon[j], ab = polygon[i] - a;
        const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
        least_m = std::min(least_m, norm(p - (a + t * ab)));
    }
    return least_m;
}

struct Touches {
    int samples = 0;                  // inside or on a barrier, or on or outside the boundary
    double deepest_m = 0.0;           // how far the worst of them is past the outline
    double least_clear_m = INFINITY;  // the nearest any clear sample comes to an outline
};

void check_point(Vec2 p, const PlanningScene& scene, Touches& touches) {
    double depth_m = -1.0, clear_m = INFINITY;
    for (const Barrier& b : scene.barriers) {
        const double d_m = distance_to_outline_m(p, b.vertices);
        if (inside_or_on(p, b.vertices))
            depth_m = std::max(depth_m, d_m);
        else
            clear_m = std::min(clear_m, d_m);
    }
    const double boundary_m = distance_to_outline_m(p, scene.boundary);
    if (!inside_or_on(p, scene.boundary) || boundary_m == 0.0)
        depth_m = std::max(depth_m, boundary_m);
    else
        clear_m = std::min(clear_m, boundary_m);
    if (depth_m >= 0.0) {
        ++touches.samples;
        touches.deepest_m = std::max(touches.deepest_m, depth_m);
    } else {
        touches.least_clear_m = std::min(touches.least_clear_m, clear_m);
    }
}

const char* cause_name(NoPathCause cause) {
    switch (cause) {
        case NoPathCause::None: return "none";
        case NoPathCause::StartNotClear: return "start not clear";
        case NoPathCause::GoalNotClear: return "goal not clear";
        case NoPathCause::StartCornered: return "start cornered";
        case NoPathCause::GoalCornered: return "goal cornered";
        case NoPathCause::WalledApart: return "walled apart";
        case NoPathCause::SearchExhausted: return "search exhausted";
        case NoPathCause::BudgetSpent: return "budget spent";
    }
    return "?";
}

double pose_miss_m(const Pose& a, const Pose& b) { return norm(a.position() - b.position()); }

double excess_pct(double length_m, const PlanningQuery& q) {
    return q.best_known_m ? 100.0 * (length_m / *q.best_known_m - 1.0) : kNaN;
}

// --- Haulpath ---------------------------------------------------------------

void BM_PlanLeg(benchmark::State& state, const PlanningQuery& q) {
    const PlanningScene& scene = crusher_pad();
    const Obstacles obstacles(scene.barriers, &scene.boundary);
    // A point truck with no margin, as the scene says (the planner still keeps
    // kMinPlannedClearanceM).
    const PlanningSite site{&obstacles, BodyShape{}, 0.0, scene.turning_radius_m, WordSet::All};
    const LegGoal goal{{q.to}, nullptr, {}};
    LegPlan plan;
    for (auto _ : state) {
        plan = plan_leg(q.from, goal, site);
        benchmark::DoNotOptimize(plan.path.segments.data());
    }
    const bool found = plan.status != PlanStatus::NoPath;
    const double length_m = found ? plan.path.length_m() : kNaN;
    Touches touches;
    if (found)
        for (const Pose& p : plan.path.sample(kVerifyStepM)) check_point(p.position(), scene, touches);
    state.counters["free_space_m"] = plan.plain.length_m();
    state.counters["status"] = plan.status == PlanStatus::Direct ? 0 : plan.status == PlanStatus::Planned ? 1 : 2;
    state.counters["length_m"] = length_m;
    state.counters["best_known_m"] = q.best_known_m.value_or(kNaN);
    state.counters["excess_pct"] = excess_pct(length_m, q);
    state.counters["checks"] = plan.checks;
    state.counters["searches"] = plan.searches;
    state.counters["nodes"] = plan.nodes;
    state.counters["touching_samples"] = touches.samples;
    state.counters["deepest_m"] = touches.deepest_m;
    state.counters["least_clear_m"] = found ? touches.least_clear_m : kNaN;
    // Where the path ends against the query's goal: 0 unless the path is wrong.
    state.counters["end_miss_m"] = found ? pose_miss_m(plan.path.end_pose(), q.to) : kNaN;
    state.SetLabel(found ? plan.path.form() : std::string("no path: ") + cause_name(plan.cause));
}

#ifdef HAULPATH_HAVE_OMPL
namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kOmplBoundM = 300.0;
// The spacing of OMPL's state checks along an edge, as a chord (ompl_setup).
constexpr double kOmplCheckStepM = 0.1;

// Valid: inside the boundary and outside every barrier, a point as the scene's
// truck is. The boundary is checked here too: a Dubins edge between two states
// within the space's bounds can bulge out of them, and the motion validator
// asks only this.
class PadValidity : public ob::StateValidityChecker {
public:
    PadValidity(const ob::SpaceInformationPtr& si, const PlanningScene& scene) : ob::StateValidityChecker(si), scene_(scene) {}

    bool isValid(const ob::State* state) const override {
        const auto* s = state->as<ob::SE2StateSpace::StateType>();
        const Vec2 p{s->getX(), s->getY()};
        if (!inside_or_on(p, scene_.boundary)) return false;
        for (const Barrier& b : scene_.barriers)
            if (inside_or_on(p, b.vertices)) return false;
        return true;
    }

private:
    const PlanningScene& scene_;
};

// Seeded once, before OMPL makes its first RNG (a later setSeed is ignored):
// every RNG takes its seed from this one in the order they are made, so the
// same command line samples alike (the time budget still makes runs differ
// with the machine's load).
void ompl_once() {
    static const bool done = [] {
        ompl::RNG::setSeed(20240611);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        return true;
    }();
    (void)done;
}

struct OmplSetup {
    std::shared_ptr<ob::DubinsStateSpace> space;
    ob::SpaceInformationPtr si;
};

OmplSetup ompl_setup(const PlanningScene& scene) {
    OmplSetup o;
    o.space = std::make_shared<ob::DubinsStateSpace>(scene.turning_radius_m);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-kOmplBoundM);
    bounds.setHigh(kOmplBoundM);
    o.space->setBounds(bounds);
    // The fraction is of each subspace's own extent, and an edge's check count
    // is the largest of its subspaces' counts (CompoundStateSpace), so the
    // position's share is relative to the (x, y) box's diagonal, 600*sqrt(2) m,
    // not the 600 m side nor the SE(2) extent (which adds 0.5*pi for the yaw).
    // It bounds the chord between checks, not the Dubins arc length between
    // them: an edge that loops is checked more coarsely (max_check_step_m).
    const double xy_extent_m = o.space->getSubspace(0)->getMaximumExtent();
    o.si = std::make_shared<ob::SpaceInformation>(o.space);
    o.si->setStateValidityChecker(std::make_shared<PadValidity>(o.si, scene));
    o.si->setMotionValidator(std::make_shared<ob::DubinsMotionValidator>(o.si));
    o.si->setStateValidityCheckingResolution(kOmplCheckStepM / xy_extent_m);
    o.si->setup();
    return o;
}

void set_pose(ob::ScopedState<ob::DubinsStateSpace>& s, const Pose& p) {
    // Both frames: x east, y north, yaw in radians counter-clockwise from +x.
    // Haulpath's headings are in [0, 2*pi); OMPL's SO(2) takes [-pi, pi) and
    // drops a start or goal outside it as out of bounds (a heading of exactly
    // pi included), so the yaw is wrapped OMPL's way.
    s->setXY(p.x_m, p.y_m);
    s->setYaw(p.heading_rad);
    s.getSpace()->enforceBounds(s.get());
}

Pose pose_of(const ob::State* state) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return {s->getX(), s->getY(), s->getYaw()};
}

struct OmplRun {
    bool found = false;
    double length_m = kNaN;
    Touches touches;
    double end_miss_m = 0.0;
    double max_check_step_m = 0.0;  // the longest Dubins arc between two of OMPL's checks on an edge of the path
};

// Along each edge at kVerifyStepM, by OMPL's own Dubins interpolation.
void verify(const og::PathGeometric& path, const OmplSetup& o, const PlanningScene& scene, const PlanningQuery& q, OmplRun& run) {
    ob::State* sample = o.space->allocState();
    for (size_t i = 0; i + 1 < path.getStateCount(); ++i) {
        const ob::State* a = path.getState(i);
        const ob::State* b = path.getState(i + 1);
        const double edge_m = o.space->distance(a, b);
        const unsigned checks = std::max(1u, o.space->validSegmentCount(a, b));
        run.max_check_step_m = std::max(run.max_check_step_m, edge_m / checks);
        const int steps = std::max(1, static_cast<int>(std::ceil(edge_m / kVerifyStepM)));
        bool first = true;
        ob::DubinsStateSpace::DubinsPath dubins;
        for (int k = i == 0 ? 0 : 1; k <= steps; ++k) {
            o.space->interpolate(a, b, static_cast<double>(k) / steps, first, dubins, sample);
            check_point(pose_of(sample).position(), scene, run.touches);
        }
    }
    o.space->freeState(sample);
    run.end_miss_m = pose_miss_m(pose_of(path.getState(path.getStateCount() - 1)), q.to);
}

void BM_OmplBitStar(benchmark::State& state, const PlanningQuery& q, double budget_s) {
    ompl_once();
    const PlanningScene& scene = crusher_pad();
    const OmplSetup o = ompl_setup(scene);
    ob::ScopedState<ob::DubinsStateSpace> start(o.space), goal(o.space);
    set_pose(start, q.from);
    set_pose(goal, q.to);
    std::vector<OmplRun> runs;
    for (auto _ : state) {
        auto pdef = std::make_shared<ob::ProblemDefinition>(o.si);
        pdef->setStartAndGoalStates(start, goal);
        pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(o.si));
        // BIT* uses k-nearest by default, and then insists on this name.
        auto planner = std::make_shared<og::BITstar>(o.si, "kBITstar");
        planner->setProblemDefinition(pdef);
        planner->setup();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(budget_s));
        state.PauseTiming();
        OmplRun run;
        run.found = status == ob::PlannerStatus::EXACT_SOLUTION;
        if (run.found) {
            const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
            run.length_m = path.length();
            verify(path, o, scene, q, run);
        }
        runs.push_back(run);
        state.ResumeTiming();
    }
    std::vector<double> lengths_m;
    OmplRun all;  // summed or worst over the paths found
    int clipping_paths = 0;
    for (const OmplRun& r : runs) {
        if (!r.found) continue;
        lengths_m.push_back(r.length_m);
        all.touches.samples += r.touches.samples;
        all.touches.deepest_m = std::max(all.touches.deepest_m, r.touches.deepest_m);
        all.touches.least_clear_m = std::min(all.touches.least_clear_m, r.touches.least_clear_m);
        all.end_miss_m = std::max(all.end_miss_m, r.end_miss_m);
        all.max_check_step_m = std::max(all.max_check_step_m, r.max_check_step_m);
        if (r.touches.samples > 0) ++clipping_paths;
    }
    std::sort(lengths_m.begin(), lengths_m.end());
    const bool any = !lengths_m.empty();
    const size_t n = lengths_m.size();
    const double median_m = !any ? kNaN : n % 2 ? lengths_m[n / 2] : 0.5 * (lengths_m[n / 2 - 1] + lengths_m[n / 2]);
    // OMPL's Dubins length with no barriers, against the scene's free_space_m:
    // the same number says both frames agree.
    state.counters["free_space_m"] = o.space->distance(start.get(), goal.get());
    state.counters["found"] = static_cast<double>(n);  // of the iterations
    state.counters["length_m"] = median_m;             // the median of the paths found
    state.counters["length_min_m"] = any ? lengths_m.front() : kNaN;
    state.counters["length_max_m"] = any ? lengths_m.back() : kNaN;
    state.counters["best_known_m"] = q.best_known_m.value_or(kNaN);
    state.counters["excess_pct"] = excess_pct(median_m, q);
    state.counters["touching_samples"] = all.touches.samples;  // over all the paths found
    state.counters["clipping_paths"] = clipping_paths;
    state.counters["deepest_m"] = all.touches.deepest_m;
    state.counters["least_clear_m"] = any ? all.touches.least_clear_m : kNaN;
    state.counters["end_miss_m"] = any ? all.end_miss_m : kNaN;
    state.counters["max_check_step_m"] = any ? all.max_check_step_m : kNaN;
}
#endif

// Registered at start-up, one benchmark per query of the scene's file. Debian's
// libompl keeps the asserts of DubinsPath's constructor (segment lengths >= 0),
// which have been seen to abort the process about once in four million Dubins
// calls: the long runs are few, and an abort is left to show.
const bool registered = [] {
    for (const PlanningQuery& q : crusher_pad().queries) {
        benchmark::RegisterBenchmark(("BM_PlanLeg/" + q.name).c_str(), BM_PlanLeg, q)->Unit(benchmark::kMillisecond);
#ifdef HAULPATH_HAVE_OMPL
        benchmark::RegisterBenchmark(("BM_OmplBitStar/" + q.name + "/50ms").c_str(), BM_OmplBitStar, q, 0.05)
            ->Iterations(5)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("BM_OmplBitStar/" + q.name + "/5s").c_str(), BM_OmplBitStar, q, 5.0)
            ->Iterations(3)
            ->Unit(benchmark::kMillisecond);
#endif
    }
    return true;
}();

}  // namespace
