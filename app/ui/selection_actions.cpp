#include "selection_actions.h"

#include "haulpath/scene/outline_edits.h"
#include "multi_select.h"
#include "selection_edits.h"

namespace haulpath::ui {

void deleteSelection(AppState& state) {
    validateGroup(state.ui);
    if (!state.ui.group.empty()) {
        deleteSelectedItems(state);
        return;
    }
    Selection& selection = state.ui.selection;
    const bool vertex = selection.kind == ItemKind::Outline && selection.vertex >= 0;
    if (!deleteSelected(state.doc, selection) && vertex) {
        state.ui.status = "An outline keeps three vertices at least: select the whole outline to delete it";
    }
}

bool canDuplicate(const UiState& ui) {
    const Selection& selection = ui.selection;
    return !ui.group.empty() || selection.kind == ItemKind::Entry || selection.kind == ItemKind::Exit ||
           selection.kind == ItemKind::Dump || (selection.kind == ItemKind::Outline && selection.index != kBoundary);
}

void duplicateSelection(AppState& state) {
    const double by_m = state.ui.view.metresFromPixels(kDuplicateOffsetPx);
    if (!duplicateSelectedItems(state, {by_m, -by_m}))
        state.ui.status = "Nothing to duplicate: select a pair, a dump or a barrier (the site has the most it can hold?)";
}

}  // namespace haulpath::ui
