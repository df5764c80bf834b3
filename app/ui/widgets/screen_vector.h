#pragma once
// Arithmetic on screen positions and offsets in pixels, which ImGui 1.86's
// ImVec2 leaves to the caller (its operators are opt-in, and internal).
#include <cmath>

#include <imgui.h>

namespace haulpath::ui {

inline ImVec2 add(ImVec2 a, ImVec2 b) { return ImVec2(a.x + b.x, a.y + b.y); }
inline ImVec2 sub(ImVec2 a, ImVec2 b) { return ImVec2(a.x - b.x, a.y - b.y); }
inline ImVec2 scale(ImVec2 a, float s) { return ImVec2(a.x * s, a.y * s); }
inline float length(ImVec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

}  // namespace haulpath::ui
