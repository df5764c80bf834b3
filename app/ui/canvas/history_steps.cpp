#include "canvas/history_steps.h"

#include <string>

namespace haulpath::ui {

namespace {

std::string more(std::size_t n, const char* what) {
    return n == 0 ? std::string("nothing more to ") + what
                  : std::to_string(n) + (n == 1 ? " more step to " : " more steps to ") + what;
}

}  // namespace

void undoStep(Document& doc, CanvasState& canvas) {
    if (!doc.canUndo()) return;
    doc.undo();
    canvas.status = "Undone; " + more(doc.undoCount(), "undo");
}

void redoStep(Document& doc, CanvasState& canvas) {
    if (!doc.canRedo()) return;
    doc.redo();
    canvas.status = "Redone; " + more(doc.redoCount(), "redo");
}

}  // namespace haulpath::ui
