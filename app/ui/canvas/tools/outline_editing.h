#pragma once
// Editing the site's outlines on the canvas: the "+ Barrier" and "+ Boundary"
// tools, and the selected outline's vertex knobs (drag to move a vertex,
// double-click an edge to insert one, drag the inside of a barrier to move it
// whole). Every change goes through the document and is refused, with the
// reason in the status line, when the outline would stop being simple.
#include <imgui.h>

#include "canvas/canvas_state.h"
#include "document/document.h"
#include "haulpath/geom/polygon.h"

namespace haulpath::ui {

// The "+ Barrier" and "+ Boundary" tools: each click places a vertex, a
// double click or Enter closes the outline, Backspace takes back the last
// vertex, Esc drops it all.
struct OutlineTool {
    bool active = false;
    bool boundary = false;  // drawing the site's boundary rather than a barrier
    Polygon vertices;
};

// A selected barrier or boundary dragged by its inside, moved as a whole.
struct OutlineMove {
    bool active = false;
    Vec2 last_m;  // the cursor on the previous frame of the drag
};

// Starts drawing a new barrier (or the boundary, replacing any).
void beginOutline(CanvasState& ui, OutlineTool& tool, bool boundary);
// Closes the outline being drawn: adds it when it is a simple polygon.
void finishOutline(Document& doc, CanvasState& ui, OutlineTool& tool);
void cancelOutline(CanvasState& ui, OutlineTool& tool);

// The tool's clicks and keys while it runs; true when it took the input.
bool outlineToolInput(Document& doc, CanvasState& ui, OutlineTool& tool, bool background_hovered);
void drawOutlineTool(ImDrawList* draw, const CanvasState& ui, const OutlineTool& tool);

// The selected outline's vertex knobs; submit before the canvas background.
void outlineVertexHandles(ImDrawList* draw, Document& doc, CanvasState& ui, bool interactive);

// A press on the canvas background at `world_m` with nothing else under the
// cursor: selects the outline there, starts moving a selected barrier, or on a
// double click inserts a vertex into the selected outline's nearest edge.
// Returns true when it took the click.
bool outlineClick(Document& doc, CanvasState& ui, OutlineMove& move, Vec2 world_m, bool double_click);
// Carries a barrier being moved along with the cursor while the canvas is held.
void outlineDrag(Document& doc, CanvasState& ui, OutlineMove& move, bool background_active);

}  // namespace haulpath::ui
