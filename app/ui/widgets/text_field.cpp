#include "widgets/text_field.h"

#include <imgui.h>
#include <imgui_stdlib.h>

namespace haulpath::ui {

bool textField(WidgetState& ui, const char* label, const char* hint, const std::string& current, std::string& typed) {
    TextEdit& edit = ui.text_edit;
    const ImGuiID id = ImGui::GetID(label);
    std::string shown = current;
    std::string& text = edit.id == id ? edit.text : shown;
    ImGui::InputTextWithHint(label, hint, &text);
    if (ImGui::IsItemActivated()) {
        edit.id = id;
        edit.text = text;
    }
    if (!ImGui::IsItemDeactivated() || edit.id != id) return false;
    typed = edit.text;
    edit = TextEdit{};
    return ImGui::IsItemDeactivatedAfterEdit() && typed != current;
}

}  // namespace haulpath::ui
