#pragma once
// The site canvas: backdrop, solved paths, handles for every directed point,
// and the pointer gestures (pan, zoom at the cursor, pick a path, insert a
// waypoint by double-clicking a path section). The window and the off-screen
// canvas view both draw it; the view switches its input off.
#include <vector>

#include "app_state.h"

namespace haulpath::ui {

struct CanvasOptions {
    // Off: the same picture, with nothing to hover, drag or click (rendered
    // images for reports and slides).
    bool interactive = true;
};

// Draws into the rest of the current window.
void drawCanvas(AppState& state, const CanvasOptions& options = {});

// Frames the site image, or every point and path when there is none.
void fitSite(AppState& state);
// Fits the view to the selected item (a point with room round it for the
// truck to turn, an outline whole), or to the selected route's paths; false
// when nothing is selected.
bool zoomToSelection(AppState& state);

// Colour index of each route of `solution`: a route keeps the colour it first
// had this session while others come and go (a dump deleted repaints no other
// route, nor does its undo); a new route takes the lowest colour free. Colours
// beyond the palette repeat it; the legend names each route.
std::vector<int> routeColourIndices(UiState& ui, const Solution& solution);

// Index of `key` in solution.routes, or -1.
int findRoute(const Solution& solution, const RouteKey& key);

}  // namespace haulpath::ui
