#pragma once
// What the canvas draws under its handles and markers: the site image or grid,
// the barriers, the turntables, the envelopes and the routes, the selected
// route last; through the cached layer of canvas/route_layer.h when the shell
// has a painter for it.
#include <vector>

#include "canvas/path_drawing.h"
#include "canvas/route_layer.h"
#include "state/app_state.h"

namespace haulpath::ui {

// Draws the site and its routes into `draw`, through the layer when `painter`
// has a callback, and finds the path under `cursor` among every route.
// `colour_of_route` and `selected_route` as the canvas worked them out this
// frame (routeColourIndices, findRoute).
void drawSiteAndRoutes(AppState& state, RouteLayer& layer, const LayerPainter& painter, ImDrawList* draw,
                       const std::vector<int>& colour_of_route, int selected_route, ImVec2 cursor, PathHit& hit);

}  // namespace haulpath::ui
