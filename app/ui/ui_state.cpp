#include "ui_state.h"

namespace haulpath::ui {

void recordWidget(UiState& ui, const std::string& name) {
    if (ui.record_widgets) ui.widget_rects[name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
}

}  // namespace haulpath::ui
