#include "haulpath/scene/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "haulpath/scene/solve.h"

namespace haulpath {

namespace {

std::string number(double value, const char* unit) {
    char text[48];
    std::snprintf(text, sizeof text, "%g %s", value, unit);
    return text;
}

// The scene with every pinned reverse point let go, so the rule places them.
Scene unpinned(Scene scene) {
    for (RouteSettings& route : scene.routes) route.reverse_point.reset();
    return scene;
}

int pinned_count(const Scene& scene) {
    int count = 0;
    for (const RouteSettings& route : scene.routes) count += route.reverse_point.has_value() ? 1 : 0;
    return count;
}

SensitivityGroup rule_sets(const Scene& scene, PlanMemo& memo) {
    SensitivityGroup group{"Rule set", "the paper's rules and ours, every reverse point placed by the rule", {}};
    Scene paper = unpinned(scene);
    paper.solver.dubins_words = WordSet::Paper;
    paper.solver.turntable_entry = TurntableEntryRule::Paper;
    paper.solver.reverse_point = ReversePointRule::Paper;
    paper.solver.min_reverse_straight_m.reset();
    group.cases.push_back(sensitivity_case(paper, "paper rules", &memo));
    for (ReversePointRule rule : {ReversePointRule::Fastest, ReversePointRule::Cheapest}) {
        Scene ours = unpinned(scene);
        ours.solver.dubins_words = WordSet::All;
        ours.solver.turntable_entry = TurntableEntryRule::Exact;
        ours.solver.reverse_point = rule;
        ours.solver.min_reverse_straight_m.reset();
        group.cases.push_back(sensitivity_case(ours, rule == ReversePointRule::Fastest ? "exact entry, fastest"
                                                                                       : "exact entry, cheapest",
                                                &memo));
    }
    const int pinned = pinned_count(scene);
    SensitivityCase own = sensitivity_case(
        scene, pinned > 0 ? "the project's, " + std::to_string(pinned) + " pinned" : "the project's rules", &memo);
    own.project = true;
    group.cases.push_back(own);
    return group;
}

SensitivityGroup straights(const Scene& scene, PlanMemo& memo) {
    SensitivityGroup group{"Minimum reverse straight", "the project's rule, every reverse point placed by it", {}};
    const bool none_pinned = pinned_count(scene) == 0;
    for (double straight_m : {0.0, 15.0, 30.0, 45.0}) {
        Scene s = unpinned(scene);
        s.solver.min_reverse_straight_m = straight_m;
        SensitivityCase c = sensitivity_case(s, number(straight_m, "m"), &memo);
        c.project = none_pinned && scene.solver.effective_min_reverse_straight_m() == straight_m;
        group.cases.push_back(c);
    }
    return group;
}

SensitivityGroup gear_changes(const Scene& scene, PlanMemo& memo) {
    SensitivityGroup group{"Stop to change gear", "at the reverse point, idling; the rest as the project sets", {}};
    for (double stop_s : {0.0, 5.0, 10.0}) {
        Scene s = scene;
        s.truck.gear_change_s = stop_s;
        SensitivityCase c = sensitivity_case(s, number(stop_s, "s"), &memo);
        c.project = scene.truck.gear_change_s == stop_s;
        group.cases.push_back(c);
    }
    return group;
}

SensitivityGroup reverse_speeds(const Scene& scene, PlanMemo& memo) {
    SensitivityGroup group{"Reverse speed", "the truck's top speed in reverse; the rest as the project sets", {}};
    for (double factor : {0.5, 1.0, 1.5, 2.0}) {
        Scene s = scene;
        s.truck.max_reverse_speed_kmh *= factor;
        SensitivityCase c = sensitivity_case(s, number(s.truck.max_reverse_speed_kmh, "km/h"), &memo);
        c.project = factor == 1.0;
        group.cases.push_back(c);
    }
    return group;
}

SensitivityGroup turntable_speeds(const Scene& scene, PlanMemo& memo) {
    SensitivityGroup group{"Turntable speed", "its top angular speed; the rest as the project sets", {}};
    for (double factor : {0.5, 1.0, 2.0}) {
        Scene s = scene;
        s.turntable.max_angular_speed_degps *= factor;
        SensitivityCase c = sensitivity_case(s, number(s.turntable.max_angular_speed_degps, "deg/s"), &memo);
        c.project = factor == 1.0;
        group.cases.push_back(c);
    }
    return group;
}

}  // namespace

SensitivityCase sensitivity_case(const Scene& scene, const std::string& label, PlanMemo* memo) {
    const Solution solution = solve_figures(scene, memo);
    SensitivityCase c;
    c.label = label;
    c.annual = solution.annual;
    double share_sum = 0.0;
    bool first = true;
    for (const RouteResult& route : solution.routes) {
        if (!route.error.empty()) {
            ++c.failed;
            continue;
        }
        ++c.routes;
        share_sum += route.trip_share;
        c.per_trip.time_s += route.trip_share * route.saving.time_s;
        c.per_trip.fuel_l += route.trip_share * route.saving.fuel_l;
        c.per_trip.tyre_mm += route.trip_share * route.saving.tyre_mm;
        c.per_trip.cost += route.trip_share * route.saving.cost;
        c.min_time_s = first ? route.saving.time_s : std::min(c.min_time_s, route.saving.time_s);
        c.max_time_s = first ? route.saving.time_s : std::max(c.max_time_s, route.saving.time_s);
        first = false;
    }
    if (share_sum > 0.0) {
        c.per_trip.time_s /= share_sum;
        c.per_trip.fuel_l /= share_sum;
        c.per_trip.tyre_mm /= share_sum;
        c.per_trip.cost /= share_sum;
    } else {
        c.per_trip = Saving{};
    }
    return c;
}

std::vector<SensitivityGroup> sensitivity(const Scene& scene) {
    // Every case is the same site: each leg is planned once, for all of them.
    PlanMemo memo;
    return {rule_sets(scene, memo), straights(scene, memo), gear_changes(scene, memo), reverse_speeds(scene, memo),
            turntable_speeds(scene, memo)};
}

}  // namespace haulpath
