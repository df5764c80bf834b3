#include "widgets/number_field.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "widgets/typed_number.h"
#include "widgets/wrapped_text.h"

namespace haulpath::ui {

namespace {

constexpr float kBoxWidth = 120.0f;

std::string shown(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

// The value as the field shows it, in its printf format.
std::string formatted(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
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
    // While the user types, the field holds what is typed, not the scene's
    // value. The text is read only when applied: a comma or any other
    // character is never filtered out of it.
    const std::string value_text = formatted(field.format, *field.value);
    std::string text = edit.id == id ? edit.text : value_text;
    ImGui::SetNextItemWidth(kBoxWidth);
    ImGui::InputText(label.c_str(), &text, ImGuiInputTextFlags_AutoSelectAll);
    // The box alone, not its label: a click there starts typing.
    if (widget && ui.record_widgets) {
        const ImVec2 min = ImGui::GetItemRectMin();
        ui.widget_rects[widget] = {min, ImVec2(min.x + kBoxWidth, ImGui::GetItemRectMax().y)};
    }
    tooltip(field);
    if (ImGui::IsItemActive()) {
        if (edit.id != id) edit.shown = value_text;
        edit.id = id;
        edit.text = text;
    }
    bool applied = false;
    if (ImGui::IsItemDeactivated() && edit.id == id) {
        edit.id = 0;
        // Left as it was shown (Esc, or nothing typed): the value stands as it
        // is, not as rounded for showing.
        if (ImGui::IsItemDeactivatedAfterEdit() && text != edit.shown) {
            const TypedNumber typed = parseTypedNumber(text);
            if (!typed.ok) {
                ui.field_error.field = id;
                ui.field_error.message = typed.problem;
            } else if (field.range.contains(typed.value)) {
                applied = *field.value != typed.value;
                *field.value = typed.value;
                if (ui.field_error.field == id) ui.field_error = FieldError{};
            } else {
                ui.field_error.field = id;
                ui.field_error.message = field.range.problem(shown(typed.value));
            }
        }
    }
    if (ui.field_error.field == id && id != 0) {
        textWrapped("  " + ui.field_error.message + "; kept " + shown(*field.value),
                    ImGui::GetColorU32(ImVec4(1.0f, 0.45f, 0.4f, 1.0f)));
        // So that a test can tell under which field the message stands.
        if (widget) recordWidget(ui, std::string(widget) + ".error");
    }
    return applied;
}

}  // namespace haulpath::ui
