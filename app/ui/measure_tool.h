#pragma once
// The measure tool: the distance and bearing between two points of the site,
// as a surveyor's tape. Click two points, or drag from one to the other; the
// line, its length in metres and its bearing in degrees show live, and stay
// until the next measurement. Ctrl snaps each end as a dragged point snaps.
// M or the toolbar's Measure turns it on and off; Esc turns it off.
#include <imgui.h>

#include "app_state.h"

namespace haulpath::ui {

void toggleMeasure(AppState& state);

// The canvas's clicks while the tool is on; true when it took them.
bool measureInput(AppState& state, bool background_hovered);

void drawMeasure(AppState& state, ImDrawList* draw);

// "86.60 m, bearing 60.0°": what the tool shows for a line from `a` to `b`.
// A grid bearing as a true bearing, in [0, 360), true north lying at
// `north_deg` on the grid.
double trueBearingDeg(double grid_bearing_deg, double north_deg);
// With true north off the grid's (Site::north_deg), the true bearing too.
std::string measureText(Vec2 a_m, Vec2 b_m, double north_deg = 0.0);

}  // namespace haulpath::ui
