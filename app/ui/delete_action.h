#pragma once
// Delete, from the menu, the key, the toolbar or the inspector: the selected
// item goes through the document, and what cannot go says why.
#include "app_state.h"

namespace haulpath::ui {

void deleteSelection(AppState& state);

}  // namespace haulpath::ui
