#include "widgets/widget_state.h"

namespace haulpath::ui {

void recordWidget(WidgetState& widgets, const std::string& name) {
    if (widgets.record_widgets) widgets.widget_rects[name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
}

}  // namespace haulpath::ui
