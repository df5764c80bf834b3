#include "widgets/number_field.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace haulpath::ui {

namespace {

constexpr float kBoxWidth = 120.0f;

std::string shown(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

void tooltip(const Field& field) {
    if (!ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    ImGui::Text("%s, %s", field.label, field.unit);
    ImGui::TextDisabled("plausible: %s", field.range.text().c_str());
    if (field.source) ImGui::TextDisabled("default %s (%s)", shown(field.default_value).c_str(), field.source);
    ImGui::TextDisabled("Enter or click away to apply; Esc to cancel");
    ImGui::EndTooltip();
}

}  // namespace

bool numberField(WidgetState& ui, const Field& field, const char* widget) {
    const std::string label = std::string(field.label) + " (" + field.unit + ")";
    const ImGuiID id = ImGui::GetID(label.c_str());
    NumberEdit& edit = ui.number_edit;
    // While the user types, the field holds what is typed, not the scene's value.
    double typed = edit.id == id ? edit.value : *field.value;
    ImGui::SetNextItemWidth(kBoxWidth);
    ImGui::InputDouble(label.c_str(), &typed, 0.0, 0.0, field.format);
    // The box alone, not its label: a click there starts typing.
    if (widget && ui.record_widgets) {
        const ImVec2 min = ImGui::GetItemRectMin();
        ui.widget_rects[widget] = {min, ImVec2(min.x + kBoxWidth, ImGui::GetItemRectMax().y)};
    }
    tooltip(field);
    if (ImGui::IsItemActive()) {
        edit.id = id;
        edit.value = typed;
    }
    bool applied = false;
    if (ImGui::IsItemDeactivated() && edit.id == id) {
        edit.id = 0;
        if (ImGui::IsItemDeactivatedAfterEdit()) {
            if (field.range.contains(typed)) {
                applied = *field.value != typed;
                *field.value = typed;
                if (ui.field_error.field == id) ui.field_error = FieldError{};
            } else {
                ui.field_error.field = id;
                ui.field_error.message = field.range.problem(std::isfinite(typed) ? shown(typed) : "not a number");
            }
        }
    }
    if (ui.field_error.field == id && id != 0) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "  %s; kept %s", ui.field_error.message.c_str(),
                           shown(*field.value).c_str());
        ImGui::PopTextWrapPos();
        // So that a test can tell under which field the message stands.
        if (widget) recordWidget(ui, std::string(widget) + ".error");
    }
    return applied;
}

}  // namespace haulpath::ui
