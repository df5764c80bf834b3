#pragma once
// The Help menu: the controls (the README's table, row for row) and what
// Haulpath is.
#include <vector>

#include "app_state.h"

namespace haulpath::ui {

struct Control {
    const char* to;   // what the user wants, as the README's "To" column says it
    const char* how;
};

// Every control the app has, in the README's order.
const std::vector<Control>& controls();

void drawHelpMenu(AppState& state);
// The Controls and About windows, while open.
void drawHelpWindows(AppState& state);

}  // namespace haulpath::ui
