#include "widgets/line_wrap.h"

#include <imgui.h>

namespace haulpath::ui {

void sameLineOrWrap(float next_width_px, float spacing_px) {
    ImGui::SameLine(0.0f, spacing_px);
    // A little short of the edge, so a tool is never half cut.
    constexpr float kEdgePx = 8.0f;
    const float right_px = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x - kEdgePx;
    if (ImGui::GetCursorScreenPos().x + next_width_px > right_px) ImGui::NewLine();
}

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

// Its box, the gap, its label.
float checkWidth(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

}  // namespace haulpath::ui
