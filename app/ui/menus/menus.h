#pragma once
// The menu bar's menus, in one place: File (with Export), Edit, View and Help.
#include "state/app_state.h"

namespace haulpath::ui {

// Call between ImGui::BeginMainMenuBar and EndMainMenuBar.
void drawMenus(AppState& state);

}  // namespace haulpath::ui
