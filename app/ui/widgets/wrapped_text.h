#pragma once
// Text wrapped at spaces alone. ImGui's own wrapping also breaks after '.',
// ',' and ';', which would cut "1,130.6 h" or "(12.50, -3.00)" in two: a
// message never wraps in the middle of a number.
#include <imgui.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace haulpath::ui {

// The lines of `text` no wider than `width_px` as `width_of` measures them,
// broken at spaces (the spaces at a break dropped) and at its own newlines; a
// word wider than the width has a line of its own.
std::vector<std::string> wrapAtSpaces(std::string_view text, float width_px,
                                      const std::function<float(std::string_view)>& width_of);

// Draws `text` so wrapped at `wrap_pos_x` (in the window's own x, as
// ImGui::PushTextWrapPos takes it; 0 for the content region's right edge),
// in `colour` (0 for the style's text colour).
void textWrapped(const std::string& text, ImU32 colour = 0, float wrap_pos_x = 0.0f);

}  // namespace haulpath::ui
