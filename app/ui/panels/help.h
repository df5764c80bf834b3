#pragma once
// Help: the controls (docs/app.md's table, row for row) and what Haulpath is,
// in windows the Help menu opens.
#include <vector>

#include "state/app_state.h"

namespace haulpath::ui {

struct Control {
    const char* to;   // what the user wants, as docs/app.md's "To" column says it
    const char* how;
};

// Every control the app has, in docs/app.md's order.
const std::vector<Control>& controls();

// The Controls and About windows, while open.
void drawHelpWindows(AppState& state);

}  // namespace haulpath::ui
