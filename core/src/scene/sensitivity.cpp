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

// The cases worked out so far, on one memo of plans: every case is the same
// site, so each leg is planned once, for all of them.
struct Cases {
    PlanMemo memo;
    SensitivityWatch* watch = nullptr;

    SensitivityCase of(const Scene& scene, const std::string& label) {
        if (watch && watch->stop.load()) return {};
        SensitivityCase c = sensitivity_case(scene, label, &memo);
        if (watch) ++watch->cases_done;
        return c;
    }
};

int pinned_count(const Scene& scene) {
    int count = 0;
    for (const RouteSettings& route : scene.routes) count += route.reverse_point.has_value() ? 1 : 0;
    return count;
}

SensitivityGroup rule_sets(const Scene& scene, Cases& cases) {
    SensitivityGroup group{"Rule set", "the paper's rules and ours, every reverse point placed by the rule", {}};
    Scene paper = unpinned(scene);
    paper.solver.dubins_words = WordSet::Paper;
    paper.solver.turntable_entry = TurntableEntryRule::Paper;
    paper.solver.reverse_point = ReversePointRule::Paper;
    paper.solver.min_reverse_straight_m.reset();
    group.cases.push_back(cases.of(paper, "paper rules"));
    for (ReversePointRule rule : {ReversePointRule::Fastest, ReversePointRule::Cheapest}) {
        Scene ours = unpinned(scene);
        ours.solver.dubins_words = WordSet::All;
        ours.solver.turntable_entry = TurntableEntryRule::Exact;
        ours.solver.reverse_point = rule;
        ours.solver.min_reverse_straight_m.reset();
        group.cases.push_back(cases.of(ours, rule == ReversePointRule::Fastest ? "exact entry, fastest"
                                                                                       : "exact entry, cheapest"));
    }
    const int pinned = pinned_count(scene);
    SensitivityCase own = cases.of(
        scene, pinned > 0 ? "the project's, " + std::to_string(pinned) + " pinned" : "the project's rules");
    own.project = true;
    group.cases.push_back(own);
    return group;
}

SensitivityGroup straights(const Scene& scene, Cases& cases) {
    SensitivityGroup group{"Minimum reverse straight", "the project's rule, every reverse point placed by it", {}};
    const bool none_pinned = pinned_count(scene) == 0;
    for (double straight_m : {0.0, 15.0, 30.0, 45.0}) {
        Scene s = unpinned(scene);
        s.solver.min_reverse_straight_m = straight_m;
        SensitivityCase c = cases.of(s, number(straight_m, "m"));
        c.project = none_pinned && scene.solver.effective_min_reverse_straight_m() == straight_m;
        group.cases.push_back(c);
    }
    return group;
}

SensitivityGroup gear_changes(const Scene& scene, Cases& cases) {
    SensitivityGroup group{"Stop to change gear", "at the reverse point, idling; the rest as the project sets", {}};
    for (double stop_s : {0.0, 5.0, 10.0}) {
        Scene s = scene;
        s.truck.gear_change_s = stop_s;
        SensitivityCase c = cases.of(s, number(stop_s, "s"));
        c.project = scene.truck.gear_change_s == stop_s;
        group.cases.push_back(c);
    }
    return group;
}

SensitivityGroup reverse_speeds(const Scene& scene, Cases& cases) {
    SensitivityGroup group{"Reverse speed", "the truck's top speed in reverse; the rest as the project sets", {}};
    for (double factor : {0.5, 1.0, 1.5, 2.0}) {
        Scene s = scene;
        s.truck.max_reverse_speed_kmh *= factor;
        SensitivityCase c = cases.of(s, number(s.truck.max_reverse_speed_kmh, "km/h"));
        c.project = factor == 1.0;
        group.cases.push_back(c);
    }
    return group;
}

SensitivityGroup turntable_speeds(const Scene& scene, Cases& cases) {
    SensitivityGroup group{"Turntable speed", "its top angular speed; the rest as the project sets", {}};
    for (double factor : {0.5, 1.0, 2.0}) {
        Scene s = scene;
        s.turntable.max_angular_speed_degps *= factor;
        SensitivityCase c = cases.of(s, number(s.turntable.max_angular_speed_degps, "deg/s"));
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

std::vector<SensitivityGroup> sensitivity(const Scene& scene, SensitivityWatch* watch) {
    Cases cases;
    cases.watch = watch;
    std::vector<SensitivityGroup> groups{rule_sets(scene, cases), straights(scene, cases), gear_changes(scene, cases),
                                         reverse_speeds(scene, cases), turntable_speeds(scene, cases)};
    if (watch && watch->stop.load()) return {};
    return groups;
}

}  // namespace haulpath
