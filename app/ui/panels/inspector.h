#pragma once
// The inspector: the selected item's name, x, y and bearing as editable
// numbers (the paper's "keying in the point coordinates"), reverse-point
// pinning, and the selected route's forms and lengths.
#include "state/app_state.h"

namespace haulpath::ui {

void drawInspector(AppState& state);

}  // namespace haulpath::ui
