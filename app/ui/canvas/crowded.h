#pragma once
// A site of many routes is drawn for reading, not for picking every knob:
// past kCrowdedRoutes, the routes not selected are thin lines, and the knobs
// the solver placed (reverse points it chose, the planner's via-points) are
// shown for the selected route alone; what the user placed keeps its knobs.
#include <cstddef>

#include "haulpath/scene/solution.h"

namespace haulpath::ui {

constexpr std::size_t kCrowdedRoutes = 100;

inline bool crowded(const Solution& solution) { return solution.routes.size() > kCrowdedRoutes; }

}  // namespace haulpath::ui
