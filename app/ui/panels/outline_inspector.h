#pragma once
// The Details panel for a selected barrier or the boundary: name and kind,
// its size, and each vertex by typed coordinates.
#include "state/app_state.h"

namespace haulpath::ui {

void drawOutlineInspector(AppState& state);

}  // namespace haulpath::ui
