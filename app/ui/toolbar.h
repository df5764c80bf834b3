#pragma once
// The row above the canvas: add and delete items, fit the view, choose which
// variants to show.
#include "app_state.h"

namespace haulpath::ui {

void drawToolbar(AppState& state);

}  // namespace haulpath::ui
