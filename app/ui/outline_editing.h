#pragma once
// Editing the site's outlines on the canvas: the "+ Barrier" and "+ Boundary"
// tools, and the selected outline's vertex knobs (drag to move a vertex,
// double-click an edge to insert one, drag the inside of a barrier to move it
// whole). Every change goes through the document and is refused, with the
// reason in the status line, when the outline would stop being simple.
#include <imgui.h>

#include "app_state.h"

namespace haulpath::ui {

// Starts drawing a new barrier (or the boundary, replacing any).
void beginOutline(AppState& state, bool boundary);
// Closes the outline being drawn: adds it when it is a simple polygon.
void finishOutline(AppState& state);
void cancelOutline(AppState& state);

// The tool's clicks and keys while it runs; true when it took the input.
bool outlineToolInput(AppState& state, bool background_hovered);
void drawOutlineTool(AppState& state, ImDrawList* draw);

// The selected outline's vertex knobs; submit before the canvas background.
void outlineVertexHandles(AppState& state, ImDrawList* draw, bool interactive);

// A press on the canvas background at `world_m` with nothing else under the
// cursor: selects the outline there, starts moving a selected barrier, or on a
// double click inserts a vertex into the selected outline's nearest edge.
// Returns true when it took the click.
bool outlineClick(AppState& state, Vec2 world_m, bool double_click);
// Carries a barrier being moved along with the cursor while the canvas is held.
void outlineDrag(AppState& state, bool background_active);

}  // namespace haulpath::ui
