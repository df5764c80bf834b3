#pragma once
// The measure tool: the distance and bearing between two points of the site,
// as a surveyor's tape. Click two points, or drag from one to the other; the
// line, its length in metres and its bearing in degrees show live, and stay
// until the next measurement. Ctrl snaps each end as a dragged point snaps.
// M or the toolbar's Measure turns it on and off; Esc turns it off.
#include <imgui.h>

#include <string>

#include "canvas/canvas_state.h"

namespace haulpath::ui {

// One end, then the other.
struct MeasureTool {
    bool active = false;
    bool has_a = false;
    bool has_b = false;  // a measurement finished (it shows until the next)
    Vec2 a_m, b_m;
    bool pressed = false;  // the button is down since the first end was placed
    ImVec2 press_px;
};

void toggleMeasure(CanvasState& ui, MeasureTool& tool);

// The canvas's clicks while the tool is on; true when it took them.
bool measureInput(CanvasState& ui, MeasureTool& tool, bool background_hovered);

// `north_deg`: true north on the grid (Site::north_deg).
void drawMeasure(ImDrawList* draw, const CanvasState& ui, const MeasureTool& tool, double north_deg);

// "86.60 m, bearing 60.0°": what the tool shows for a line from `a` to `b`.
// A grid bearing as a true bearing, in [0, 360), true north lying at
// `north_deg` on the grid.
double trueBearingDeg(double grid_bearing_deg, double north_deg);
// With true north off the grid's (Site::north_deg), the true bearing too.
std::string measureText(Vec2 a_m, Vec2 b_m, double north_deg = 0.0);

}  // namespace haulpath::ui
