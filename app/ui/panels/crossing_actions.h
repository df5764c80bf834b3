#pragma once
// Reduce crossings (the button by the crossings line, and the Edit menu): the
// layout with fewer crossings (scene/reduce_crossings.h) applied to the
// document as one undo step, and a window telling what it changed, what that
// costs and what is left.
#include "state/app_state.h"

namespace haulpath::ui {

void reduceCrossings(AppState& state);

// The window with the last reduction's report, while it is open.
void drawReductionWindow(AppState& state);

}  // namespace haulpath::ui
