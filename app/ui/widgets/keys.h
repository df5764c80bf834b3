#pragma once
// Native key indices into io.KeysDown. ImGui 1.86 names only a few letters, so
// the UI reads the shells' native codes directly. They are GLFW's key codes
// (letters are their ASCII capitals); every shell and test feeds the same ones,
// and the GLFW shell checks them against GLFW's headers at compile time.
namespace haulpath::ui::keys {

constexpr int kSpace = 32;
constexpr int kA = 'A';
constexpr int kD = 'D';
constexpr int kF = 'F';
constexpr int kM = 'M';
constexpr int kN = 'N';
constexpr int kO = 'O';
constexpr int kS = 'S';
constexpr int kY = 'Y';
constexpr int kZ = 'Z';
constexpr int kEscape = 256;
constexpr int kEnter = 257;
constexpr int kTab = 258;
constexpr int kBackspace = 259;
constexpr int kDelete = 261;
constexpr int kRight = 262;
constexpr int kLeft = 263;
constexpr int kDown = 264;
constexpr int kUp = 265;
constexpr int kPageUp = 266;
constexpr int kPageDown = 267;
constexpr int kHome = 268;
constexpr int kEnd = 269;
constexpr int kLeftShift = 340;
constexpr int kLeftControl = 341;
constexpr int kLeftAlt = 342;
constexpr int kLeftSuper = 343;
constexpr int kRightShift = 344;
constexpr int kRightControl = 345;
constexpr int kRightAlt = 346;
constexpr int kRightSuper = 347;

// Shift, Control, Alt or Super, either side.
constexpr bool isModifier(int key) { return key >= kLeftShift && key <= kRightSuper; }

// Fills io.KeyMap with the codes above, for shells without an ImGui backend.
void mapImGuiKeys();

}  // namespace haulpath::ui::keys
