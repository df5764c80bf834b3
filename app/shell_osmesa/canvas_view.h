#pragma once
// The canvas view for reports and slides: the app's canvas (ui::drawCanvas)
// alone, filling the image, with its input switched off.
#include "state/app_state.h"

namespace haulpath::shell {

// A frame function like ui::drawApp: call between ImGui::NewFrame and
// ImGui::Render. It fills the display and takes no input.
void drawCanvasView(ui::AppState& state);

}  // namespace haulpath::shell
