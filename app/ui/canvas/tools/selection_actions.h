#pragma once
// Delete and duplicate, from the menu, the keys, the toolbar or the inspector:
// the selected items go through the document, and what cannot be done says
// why in the status line.
#include "canvas/canvas_state.h"
#include "document/document.h"

namespace haulpath::ui {

void deleteSelection(Document& doc, CanvasState& ui);

// The copy goes a little way south-east, where it is seen beside the original.
constexpr double kDuplicateOffsetPx = 40.0;

bool canDuplicate(const CanvasState& ui);
void duplicateSelection(Document& doc, CanvasState& ui);

}  // namespace haulpath::ui
