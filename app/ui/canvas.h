#pragma once
// The site canvas: backdrop, solved paths, handles for every directed point,
// and the pointer gestures (pan, zoom at the cursor, pick a path, insert a
// waypoint by double-clicking a path section).
#include "app_state.h"

namespace haulpath::ui {

// Draws into the rest of the current window.
void drawCanvas(AppState& state);

// Frames the site image, or every point and path when there is none.
void fitSite(AppState& state);

// Colour index of each solved route: by pair, then dump, so a route keeps its
// colour while others come and go.
std::vector<int> routeColourIndices(const Scene& scene, const Solution& solution);

// Index of `key` in solution.routes, or -1.
int findRoute(const Solution& solution, const RouteKey& key);

}  // namespace haulpath::ui
