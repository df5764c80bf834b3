#pragma once
// Drawing the site's outlines on the canvas: each barrier filled, hatched and
// edged in its kind's colour with its name, the boundary as a bold dashed edge
// with the ground outside it shaded. Everything is clipped to the viewport in
// double precision first, so an outline of any size at any zoom draws a
// bounded number of vertices.
#include <imgui.h>

#include "haulpath/scene/scene.h"
#include "selection.h"
#include "view.h"

namespace haulpath::ui {

void drawOutlines(ImDrawList* draw, const View& view, const Scene& scene, const Selection& selection);

// An outline being drawn by the "+ Barrier" or "+ Boundary" tool, with the
// rubber band from its last vertex to the cursor.
void drawOutlineInProgress(ImDrawList* draw, const View& view, const Polygon& vertices, Vec2 cursor_m, bool boundary);

// The outline's fill colour for a barrier kind (legend and inspector too).
ImU32 barrierColour(BarrierKind kind, int alpha = 255);

}  // namespace haulpath::ui
