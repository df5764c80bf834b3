#include "canvas/tools/selection_actions.h"

#include "haulpath/scene/outline_edits.h"
#include "canvas/tools/multi_select.h"
#include "document/selection_edits.h"

namespace haulpath::ui {

void deleteSelection(Document& doc, CanvasState& ui) {
    validateGroup(ui);
    if (!ui.group.empty()) {
        deleteSelectedItems(doc, ui);
        return;
    }
    Selection& selection = ui.selection;
    const bool vertex = selection.kind == ItemKind::Outline && selection.vertex >= 0;
    if (!deleteSelected(doc, selection) && vertex) {
        ui.status = "An outline keeps three vertices at least: select the whole outline to delete it";
    }
}

bool canDuplicate(const CanvasState& ui) {
    const Selection& selection = ui.selection;
    return !ui.group.empty() || selection.kind == ItemKind::Entry || selection.kind == ItemKind::Exit ||
           selection.kind == ItemKind::Dump || (selection.kind == ItemKind::Outline && selection.index != kBoundary);
}

void duplicateSelection(Document& doc, CanvasState& ui) {
    const double by_m = ui.view.metresFromPixels(kDuplicateOffsetPx);
    if (!duplicateSelectedItems(doc, ui, {by_m, -by_m}))
        ui.status = "Nothing to duplicate: select a pair, a dump or a barrier (the site has the most it can hold?)";
}

}  // namespace haulpath::ui
