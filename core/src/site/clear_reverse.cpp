#include "haulpath/site/clear_reverse.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "haulpath/site/reverse_arc_memo.h"

namespace haulpath {
namespace {

constexpr double kShapeArcStepRad = 15.0 * kPi / 180.0;
constexpr int kArcSteps = 12;  // to a half turn
constexpr double kExtraStraightsM[] = {0.0, 5.0, 10.0, 20.0, 40.0};
// Forward paths planned at most, best bound first.
constexpr int kMaxPlans = 12;
// The best candidate is then refined by pattern steps of its arc and its
// straight, halved from these, at most kMaxRefinePlans plans in all.
constexpr double kRefineArcStepRad = 7.5 * kPi / 180.0;
constexpr double kRefineStraightStepM = 2.5;
constexpr int kRefineLevels = 5;
constexpr int kRefinePasses = 3;
constexpr int kMaxRefinePlans = 40;
// A plan may spend this share of a leg's search steps: a cusp the search
// cannot reach would otherwise spend what the better-placed ones need.
constexpr long long kPlanStepsShare = 2;
// All the plans together spend at most this many legs' budgets.
constexpr int kTotalLegBudgets = 2;

// A shape as the key of the plans already made: the refinement steps back
// onto shapes the grid planned.
using ShapeKey = std::tuple<int, double, double>;
ShapeKey key_of(const ReverseShape& shape) {
    return {shape.arc_rad == 0.0 ? 0 : static_cast<int>(shape.side), shape.arc_rad, shape.straight_m};
}

struct Ranked {
    ReverseShape shape;
    ReverseApproach approach;  // forward: the free-space path
    double bound = INFINITY;
};

}  // namespace

ClearReverse choose_clear_reverse(const Pose& from, const Pose& dump, const PlanningSite& site,
                                  const std::function<double(double, double)>& objective, const ReverseLimits& limits,
                                  const std::optional<ReverseShape>& seed, const PlanBudget& budget,
                                  PlanMemo* memo) {
    const double r = site.turning_radius_m;
    std::vector<ReverseShape> shapes;
    if (seed) shapes.push_back(*seed);
    for (double extra_m : kExtraStraightsM) {
        const double straight_m = limits.min_straight_m + extra_m;
        shapes.push_back({Steer::Left, 0.0, straight_m});
        for (int k = 1; k <= kArcSteps; ++k)
            for (Steer side : {Steer::Left, Steer::Right}) shapes.push_back({side, k * kShapeArcStepRad, straight_m});
    }
    ClearReverse result;
    std::vector<Ranked> ranked;
    const double margin_m = site.effective_margin_m();
    // The reverse depends on the dump and the shape alone: the routes into
    // one dump share their checks when the caller keeps them.
    const auto reverse_conflict = [&](const Path& reverse) {
        return site.reverse_arcs ? site.reverse_arcs->first_conflict(reverse, site, margin_m)
                                 : first_conflict(reverse, site.body, *site.obstacles, margin_m);
    };
    for (const ReverseShape& shape : shapes) {
        if (shape.length_m(r) > limits.max_length_m) continue;
        ReverseApproach approach = reverse_approach_shaped(from, dump, r, site.words, shape);
        const int blocked = reverse_conflict(approach.reverse);
        if (blocked != kNoObstacle) {
            if (result.reverse_blocked_by == kNoObstacle && ranked.empty()) result.reverse_blocked_by = blocked;
            continue;
        }
        const double bound = objective(approach.forward.length_m(), approach.reverse.length_m());
        ranked.push_back({shape, std::move(approach), bound});
    }
    result.candidates_clear = static_cast<int>(ranked.size());
    if (!ranked.empty()) result.reverse_blocked_by = kNoObstacle;
    std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) { return a.bound < b.bound; });
    std::map<ShapeKey, LegPlan> planned;
    const long long total_steps = kTotalLegBudgets * budget.max_steps;
    const int total_checks = kTotalLegBudgets * budget.max_checks;
    long long steps = 0;
    const auto spent = [&] { return result.checks >= total_checks || steps >= total_steps; };
    // The forward plan to a shape's cusp, made once.
    const auto plan_to = [&](const ReverseShape& shape, const Pose& cusp) -> const LegPlan& {
        auto [it, added] = planned.try_emplace(key_of(shape));
        if (!added) return it->second;
        PlanBudget left = budget;
        left.max_checks = std::min(budget.max_checks, total_checks - result.checks);
        left.max_steps = std::min(budget.max_steps / kPlanStepsShare, total_steps - steps);
        const LegGoal goal{{cusp}, nullptr, {}};
        it->second = plan_leg_memo(memo, from, goal, site, left);
        result.checks += it->second.checks;
        steps += it->second.steps;
        return it->second;
    };
    double best = INFINITY;
    int plans = 0;
    bool failed = false;
    for (Ranked& candidate : ranked) {
        if (!(candidate.bound < best) || plans++ >= kMaxPlans || spent()) break;
        const LegPlan& forward = plan_to(candidate.shape, candidate.approach.reverse_point);
        if (forward.status == PlanStatus::NoPath) {
            if (!failed) result.first_failure = forward;
            failed = true;
            continue;
        }
        const double value = objective(forward.path.length_m(), candidate.approach.reverse.length_m());
        if (value < best) {
            best = value;
            result.shape = candidate.shape;
            result.approach = candidate.approach;
            result.approach.forward = forward.path;
            result.forward = forward;
        }
    }
    if (!result.shape) return result;
    // Between the grid's steps: move the arc and the straight while the
    // approach stays clear and costs less.
    int refine_plans = 0;
    double arc_step_rad = kRefineArcStepRad, straight_step_m = kRefineStraightStepM;
    for (int level = 0; level < kRefineLevels; ++level, arc_step_rad *= 0.5, straight_step_m *= 0.5) {
        for (int pass = 0; pass < kRefinePasses; ++pass) {
            bool improved = false;
            const ReverseShape at = *result.shape;
            const ReverseShape moves[] = {{at.side, at.arc_rad + arc_step_rad, at.straight_m},
                                          {at.side, at.arc_rad - arc_step_rad, at.straight_m},
                                          {at.side, at.arc_rad, at.straight_m + straight_step_m},
                                          {at.side, at.arc_rad, at.straight_m - straight_step_m}};
            for (const ReverseShape& shape : moves) {
                if (shape.arc_rad < 0.0 || shape.arc_rad > kPi || shape.straight_m < limits.min_straight_m ||
                    shape.length_m(r) > limits.max_length_m)
                    continue;
                if (refine_plans >= kMaxRefinePlans || spent()) return result;
                ReverseApproach approach = reverse_approach_shaped(from, dump, r, site.words, shape);
                if (objective(approach.forward.length_m(), approach.reverse.length_m()) >= best) continue;
                if (reverse_conflict(approach.reverse) != kNoObstacle) continue;
                if (!planned.count(key_of(shape))) ++refine_plans;
                const LegPlan& forward = plan_to(shape, approach.reverse_point);
                if (forward.status == PlanStatus::NoPath) continue;
                const double value = objective(forward.path.length_m(), approach.reverse.length_m());
                if (!(value < best)) continue;
                best = value;
                result.shape = shape;
                result.approach = std::move(approach);
                result.approach.forward = forward.path;
                result.forward = forward;
                improved = true;
                break;
            }
            if (!improved) break;
        }
    }
    return result;
}

}  // namespace haulpath
