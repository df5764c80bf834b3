#pragma once
// A line of text applied when the user leaves the field (Enter, a click
// elsewhere, Tab) as one edit, not on every keystroke. What is typed is held
// in WidgetState while the field is active: ImGui writes it into the caller's
// string only on the frames it changes, and a caller that starts each frame
// from the document's text would lose it on the frame the user clicks away.
#include <string>

#include "widgets/widget_state.h"

namespace haulpath::ui {

// True on the frame the user left the field with a text other than
// `current`, which is then in `typed`.
bool textField(WidgetState& ui, const char* label, const char* hint, const std::string& current, std::string& typed);

}  // namespace haulpath::ui
