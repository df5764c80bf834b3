#pragma once
// The canvas view for reports and slides: the site and the solved paths alone,
// framed on the site, with the points, the legend, the scale bar and the north
// arrow, drawn by the same functions as the app's canvas.
#include "app_state.h"

namespace haulpath::shell {

// A frame function like ui::drawApp: call between ImGui::NewFrame and
// ImGui::Render. It fills the display and takes no input.
void drawCanvasView(ui::AppState& state);

}  // namespace haulpath::shell
