#pragma once
// Several items selected at once, as in a CAD editor: Shift+click adds a
// knob or a barrier to the selection (or takes it out), a drag over empty
// canvas selects every point and barrier in its box. A drag of any of them,
// or the arrow keys, moves them all by the same metres; Alt+arrows turn them
// about their middle; Delete and Ctrl+D act on them all; each as one undo
// step (edits of one frame are one step, document/document.h).
#include <imgui.h>

#include "canvas/canvas_state.h"
#include "document/document.h"

namespace haulpath::ui {

// A box dragged over empty canvas to select the points inside it.
struct BoxSelect {
    bool pressed = false;   // the left button went down on empty canvas
    bool dragging = false;  // and moved far enough to draw the box
    ImVec2 start_px;
};

bool sameItem(const Selection& a, const Selection& b);

// Whether `item` is the selection or one of the others selected with it.
bool isInSelection(const CanvasState& ui, const Selection& item);

// A knob pressed: with `toggle` (Shift) it joins the selection (or leaves
// it); pressed inside a group it leads the group; otherwise it alone is
// selected.
void pickItem(CanvasState& ui, const Selection& item, bool toggle);

// Every entry, exit, dump, waypoint, pinned reverse point and whole barrier
// inside the box, selected; with `add`, together with what was selected.
void selectInBox(Document& doc, CanvasState& ui, Vec2 corner_a_m, Vec2 corner_b_m, bool add);

// Moves the others selected with `moved` by `by_m` (the leader was moved by
// its own edit).
void moveOthersBy(Document& doc, CanvasState& ui, const Selection& moved, Vec2 by_m);

// The group is dropped when something else chose the selection since.
void validateGroup(CanvasState& ui);

// The selection and the others selected with it, the leader first.
std::vector<Selection> selectedItems(CanvasState& ui);

// Deletes every selected item; false when nothing could go.
bool deleteSelectedItems(Document& doc, CanvasState& ui);

// Copies every selected pair, dump and barrier by `by_m` and selects the
// copies; false when none could be copied.
bool duplicateSelectedItems(Document& doc, CanvasState& ui, Vec2 by_m);

// Turns the selected items by `turn_rad` (anticlockwise) about the middle of
// their positions: each point's place and bearing, a barrier's vertices.
bool turnSelectedItems(Document& doc, CanvasState& ui, double turn_rad);

}  // namespace haulpath::ui
