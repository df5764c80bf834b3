#pragma once
// Undo and redo as the menu and the keys do them: the step taken, and the
// status line told, so that it no longer speaks of an edit that was undone.
#include "canvas/canvas_state.h"
#include "document/document.h"

namespace haulpath::ui {

void undoStep(Document& doc, CanvasState& canvas);
void redoStep(Document& doc, CanvasState& canvas);

}  // namespace haulpath::ui
