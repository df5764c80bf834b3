#pragma once
// solve(scene): a pure function, fast enough to run on every frame.
#include "haulpath/scene/crossings.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"
#include "haulpath/site/plan_memo.h"

namespace haulpath {

// `memo`, when given, keeps the legs it plans for the next solve of the same
// site (solve_route); the solution is the same with or without it.
Solution solve(const Scene& scene, PlanMemo* memo = nullptr);

// The same without the crossings between routes (left as not looked for):
// for the many solves of one site that read only the figures, such as the
// sensitivity's cases.
Solution solve_figures(const Scene& scene, PlanMemo* memo = nullptr);

// Fills in the figures that follow from the solution's routes: the annual
// saving and the turntable's fit.
void complete_figures(const Scene& scene, Solution& solution);

// Those figures and, `with_crossings`, where the routes cross in each
// variant (through `memos`, one a variant, when the caller keeps them; then
// a deadline may leave pairs for the next call, as route_crossings says).
void complete_solution(const Scene& scene, Solution& solution, bool with_crossings = true,
                       CrossingMemo* turntable_memo = nullptr, CrossingMemo* reverse_memo = nullptr,
                       const Deadline* deadline = nullptr);

// Whether the paths a scene solves to hang on its cost rates: only the
// "cheapest" reverse point weighs money; every other rule weighs length or time.
bool costs_choose_paths(const Scene& scene);
// `solution` (of a scene with the same paths) with every trip costed again at
// `scene`'s rates: what solve(scene) gives when costs_choose_paths() is false,
// without planning a path.
Solution recosted(const Scene& scene, Solution solution);

// Per-trip savings weighted by each route's share of trips, times the trips a year.
AnnualSaving annual_saving(const std::vector<RouteResult>& routes, const OperationsParams& ops,
                           const CostRates& rates);

}  // namespace haulpath
