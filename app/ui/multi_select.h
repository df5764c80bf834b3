#pragma once
// Several points selected at once, as in a CAD editor: Shift+click adds a
// knob to the selection (or takes it out), a drag over empty canvas selects
// every point in its box. A drag of any of them, or the arrow keys, moves
// them all by the same metres, as one undo step.
#include "app_state.h"

namespace haulpath::ui {

bool sameItem(const Selection& a, const Selection& b);

// Whether `item` is the selection or one of the others selected with it.
bool isInSelection(const UiState& ui, const Selection& item);

// A knob pressed: with `toggle` (Shift) it joins the selection (or leaves
// it); pressed inside a group it leads the group; otherwise it alone is
// selected.
void pickItem(UiState& ui, const Selection& item, bool toggle);

// Every entry, exit, dump, waypoint and pinned reverse point inside the box,
// selected; with `add`, together with what was selected.
void selectInBox(AppState& state, Vec2 corner_a_m, Vec2 corner_b_m, bool add);

// Moves the others selected with `moved` by `by_m` (the leader was moved by
// its own edit).
void moveOthersBy(AppState& state, const Selection& moved, Vec2 by_m);

// The group is dropped when something else chose the selection since.
void validateGroup(UiState& ui);

}  // namespace haulpath::ui
