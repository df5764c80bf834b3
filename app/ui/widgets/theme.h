#pragma once
// The look: a dark theme and the DejaVu Sans font, the same in every shell so
// that screenshots and off-screen renders match what users see.
namespace haulpath::ui {

constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kFontSizePx = 16.0f;

// Call once after ImGui::CreateContext, before the font atlas is built.
// Falls back to ImGui's own font when DejaVu is not installed.
void applyTheme();

}  // namespace haulpath::ui
