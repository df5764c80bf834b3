#pragma once
// What the small widgets keep between frames: the number or text field being
// typed into, a typed value refused, and the rectangles of named widgets, recorded
// only when asked, so that scripted input (tests, the off-screen shell) finds
// the fields it types into.
#include <map>
#include <string>

#include <imgui.h>

namespace haulpath::ui {

struct WidgetRect {
    ImVec2 min;
    ImVec2 max;
};

// The number field being typed into, and what it holds so far.
struct NumberEdit {
    ImGuiID id = 0;
    std::string text;   // as typed so far
    std::string shown;  // as the field showed the value when typing began
};

// The text field being typed into (widgets/text_field.h), and what it holds.
struct TextEdit {
    ImGuiID id = 0;
    std::string text;
};

// A typed value outside its range: shown under the field, not applied. Kept
// by the field's ImGui ID, not its label: the vertex rows of an outline each
// have an "x" and a "y", and the message belongs under the one typed into.
struct FieldError {
    ImGuiID field = 0;
    std::string message;
};

struct WidgetState {
    FieldError field_error;
    NumberEdit number_edit;
    TextEdit text_edit;
    bool record_widgets = false;
    std::map<std::string, WidgetRect> widget_rects;
};

// Records the last submitted widget's rectangle under `name` when enabled.
void recordWidget(WidgetState& widgets, const std::string& name);

}  // namespace haulpath::ui
