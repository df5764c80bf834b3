#pragma once
// Delete and duplicate, from the menu, the keys, the toolbar or the inspector:
// the selected items go through the document, and what cannot be done says
// why in the status line.
#include "app_state.h"

namespace haulpath::ui {

void deleteSelection(AppState& state);

// The copy goes a little way south-east, where it is seen beside the original.
constexpr double kDuplicateOffsetPx = 40.0;

bool canDuplicate(const UiState& ui);
void duplicateSelection(AppState& state);

}  // namespace haulpath::ui
