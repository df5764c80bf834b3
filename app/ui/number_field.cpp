#include "number_field.h"

#include <imgui.h>

#include <cmath>
#include <string>

namespace haulpath::ui {

namespace {
constexpr float kBoxWidth = 120.0f;
}

bool numberField(UiState& ui, const Field& field, const char* widget) {
    double typed = *field.value;
    const std::string label = std::string(field.label) + " (" + field.unit + ")";
    ImGui::SetNextItemWidth(kBoxWidth);
    const bool edited = ImGui::InputDouble(label.c_str(), &typed, 0.0, 0.0, field.format);
    // The box alone, not its label: a click there starts typing.
    if (widget && ui.record_widgets) {
        const ImVec2 min = ImGui::GetItemRectMin();
        ui.widget_rects[widget] = {min, ImVec2(min.x + kBoxWidth, ImGui::GetItemRectMax().y)};
    }
    bool applied = false;
    if (edited) {
        const bool ok = std::isfinite(typed) && (field.bound == Bound::Positive ? typed > 0.0 : typed >= 0.0);
        if (ok) {
            applied = *field.value != typed;
            *field.value = typed;
            if (ui.field_error.field == label) ui.field_error = FieldError{};
        } else {
            ui.field_error.field = label;
            ui.field_error.message = field.bound == Bound::Positive ? "must be greater than 0" : "must be at least 0";
        }
    }
    if (ImGui::IsItemDeactivated() && ui.field_error.field == label) ui.field_error = FieldError{};
    if (ui.field_error.field == label) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "  %s: not applied", ui.field_error.message.c_str());
    }
    return applied;
}

}  // namespace haulpath::ui
