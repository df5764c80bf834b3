#pragma once
// A number typed with its unit. What is typed applies when the user presses
// Enter or leaves the field, not on every keystroke (typing 1000 goes through
// 1, 10 and 100 on its way); a value outside the field's plausible range
// (core's scene/limits.h, as the project file) is not applied, and the field
// says why and keeps the last good value.
#include "haulpath/scene/limits.h"
#include "widgets/widget_state.h"

namespace haulpath::ui {

struct Field {
    const char* label;
    const char* unit;
    double* value;
    ValueRange range;
    const char* format;
    // For the tooltip: the value a new project starts with, and where it comes
    // from ("Table 1", "ours"); none when `source` is null.
    double default_value = 0.0;
    const char* source = nullptr;
};

// True on the frame a valid, changed value was applied. `widget`, when given,
// names the field for recordWidget (and its refusal, when shown, as
// `widget` + ".error"). The field is told apart from others by its ImGui ID:
// the label within the ID stack (push an ID for rows of the same labels).
bool numberField(WidgetState& ui, const Field& field, const char* widget = nullptr);

}  // namespace haulpath::ui
