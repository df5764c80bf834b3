#pragma once
// The site canvas: backdrop, solved paths, handles for every directed point,
// and the pointer gestures (pan, zoom at the cursor, pick a path, insert a
// waypoint by double-clicking a path section). The window and the off-screen
// canvas view both draw it; the view switches its input off.
#include <vector>

#include "state/app_state.h"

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

}  // namespace haulpath::ui
