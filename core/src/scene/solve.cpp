#include "haulpath/scene/solve.h"

#include <future>

#include "haulpath/scene/crossings.h"
#include "haulpath/scene/parallel_for.h"
#include "haulpath/scene/route.h"

namespace haulpath {

AnnualSaving annual_saving(const std::vector<RouteResult>& routes, const OperationsParams& ops,
                           const CostRates& rates) {
    AnnualSaving annual;
    annual.trips = trips_per_year(ops);
    double share_total = 0.0, share_counted = 0.0, time_s = 0.0, fuel_l = 0.0, tyre_mm = 0.0;
    annual.routes_total = static_cast<int>(routes.size());
    for (const RouteResult& route : routes) {
        share_total += route.trip_share;
        if (!route.error.empty()) {
            annual.left_out.push_back(route.pair + " -> " + route.dump + ": " + route.error);
            continue;
        }
        ++annual.routes_counted;
        share_counted += route.trip_share;
        time_s += route.trip_share * route.saving.time_s;
        fuel_l += route.trip_share * route.saving.fuel_l;
        tyre_mm += route.trip_share * route.saving.tyre_mm;
    }
    if (share_total <= 0.0) return annual;
    // Each route takes the trips its share of the whole mix gives it, solved
    // or not: a route with no saving keeps its trips, which are not counted,
    // rather than handing them to the others (which would make the year's
    // saving grow as routes fail).
    const double trips_per_share = annual.trips / share_total;
    annual.trips_counted = share_counted * trips_per_share;
    annual.trips_not_counted = annual.trips - annual.trips_counted;
    annual.time_h = time_s * trips_per_share / 3600.0;
    annual.fuel_l = fuel_l * trips_per_share;
    annual.tyre_mm = tyre_mm * trips_per_share;
    annual.cost = money(annual.time_h * 3600.0, annual.fuel_l, annual.tyre_mm, rates);
    return annual;
}

bool costs_choose_paths(const Scene& scene) { return scene.solver.reverse_point == ReversePointRule::Cheapest; }

Solution recosted(const Scene& scene, Solution solution) {
    for (RouteResult& route : solution.routes) {
        for (VariantResult* v : {&route.turntable, &route.reverse})
            v->cost = money(v->time_s, v->fuel_l, v->tyre_mm, scene.costs);
        if (route.error.empty()) route.saving.cost = route.reverse.cost - route.turntable.cost;
    }
    complete_figures(scene, solution);
    return solution;
}

void complete_figures(const Scene& scene, Solution& solution) {
    solution.currency = scene.costs.currency;
    solution.origin = scene.site.origin;
    solution.annual = annual_saving(solution.routes, scene.operations, scene.costs);
    solution.turntable_fit = turntable_fit(scene.truck, scene.turntable);
}

void complete_solution(const Scene& scene, Solution& solution, bool with_crossings, CrossingMemo* turntable_memo,
                       CrossingMemo* reverse_memo, const Deadline* deadline) {
    complete_figures(scene, solution);
    if (with_crossings) {
        if (turntable_memo) turntable_memo->recycle(std::move(solution.turntable_crossings));
        if (reverse_memo) reverse_memo->recycle(std::move(solution.reverse_crossings));
        // The two variants' crossings side by side: each puts its lists
        // together on one thread, which is most of an edit's crossings on a
        // large site.
        const auto reverse = [&] {
            return route_crossings(scene, solution, CrossingVariant::Reverse, reverse_memo, deadline);
        };
        std::future<RouteCrossings> reverse_crossings;
        if (worker_threads() > 1) reverse_crossings = std::async(std::launch::async, reverse);
        RouteCrossings turntable_crossings =
            route_crossings(scene, solution, CrossingVariant::Turntable, turntable_memo, deadline);
        solution.reverse_crossings = reverse_crossings.valid() ? reverse_crossings.get() : reverse();
        solution.turntable_crossings = std::move(turntable_crossings);
    } else {
        solution.turntable_crossings = {};
        solution.reverse_crossings = {};
        solution.turntable_crossings.not_found = solution.reverse_crossings.not_found = "not looked for";
    }
}

namespace {

Solution solve_with(const Scene& scene, PlanMemo* memo, bool with_crossings) {
    Solution solution;
    const std::size_t dumps = scene.dumps.size();
    solution.routes.resize(scene.pairs.size() * dumps);
    ReverseArcMemo reverse_arcs;  // the routes into a dump check its reverses once
    parallel_for(solution.routes.size(), [&](std::size_t i) {
        const EntryExitPair& pair = scene.pairs[i / dumps];
        const DumpPoint& dump = scene.dumps[i % dumps];
        solution.routes[i] =
            solve_route(scene, pair, dump, scene.route_settings(pair.name, dump.name), memo, &reverse_arcs);
    });
    complete_solution(scene, solution, with_crossings);
    return solution;
}

}  // namespace

Solution solve(const Scene& scene, PlanMemo* memo) { return solve_with(scene, memo, true); }

Solution solve_figures(const Scene& scene, PlanMemo* memo) { return solve_with(scene, memo, false); }

}  // namespace haulpath
