#pragma once
// The arrow keys on the selection, as in a CAD editor: a move by 0.1 m (Shift
// 1 m, Ctrl 10 m) north, south, east or west; with Alt, Left and Right turn a
// directed point by 1 degree (Shift 15) anticlockwise or clockwise, and a
// barrier or several items about their middle (multi_select.h). Each press
// (and each key repeat) is one undo step.
#include "canvas/canvas_state.h"
#include "document/document.h"

namespace haulpath::ui {

constexpr double kNudgeM = 0.1;
constexpr double kNudgeShiftM = 1.0;
constexpr double kNudgeCtrlM = 10.0;
constexpr double kTurnDeg = 1.0;
constexpr double kTurnShiftDeg = 15.0;

void handleNudgeKeys(Document& doc, CanvasState& ui);

// Moves the selection by `by_m` and turns a directed point by `turn_rad`
// (anticlockwise); an outline or a vertex only moves. False when nothing
// is selected that can move.
bool nudgeSelection(Document& doc, CanvasState& ui, Vec2 by_m, double turn_rad);

}  // namespace haulpath::ui
