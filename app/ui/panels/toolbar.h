#pragma once
// The row above the canvas: add and delete items, fit the view, measure,
// choose which variants to show. It wraps in a narrow canvas, and in a very
// narrow one its tools go into a "Tools" menu.
#include "state/app_state.h"

namespace haulpath::ui {

void drawToolbar(AppState& state);

}  // namespace haulpath::ui
