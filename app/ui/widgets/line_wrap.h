#pragma once
// Items laid along a line that wraps: a narrow window puts the next item on a
// new line instead of losing it past the edge.
namespace haulpath::ui {

// Call between two items, with the next one's width: SameLine when it fits
// in the window's content region, else a new line.
void sameLineOrWrap(float next_width_px, float spacing_px = -1.0f);

// The width of a button (checkbox, radio button) labelled `label`.
float buttonWidth(const char* label);
float checkWidth(const char* label);

}  // namespace haulpath::ui
