#pragma once
// solve(scene): a pure function, fast enough to run on every frame.
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

Solution solve(const Scene& scene);

// Per-trip savings weighted by each route's share of trips, times the trips a year.
AnnualSaving annual_saving(const std::vector<RouteResult>& routes, const OperationsParams& ops,
                           const CostRates& rates);

}  // namespace haulpath
