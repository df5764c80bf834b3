#include "delete_action.h"

#include "haulpath/scene/outline_edits.h"
#include "selection_edits.h"

namespace haulpath::ui {

void deleteSelection(AppState& state) {
    Selection& selection = state.ui.selection;
    const bool vertex = selection.kind == ItemKind::Outline && selection.vertex >= 0;
    if (!deleteSelected(state.doc, selection) && vertex) {
        state.ui.status = "An outline keeps three vertices at least: select the whole outline to delete it";
    }
}

}  // namespace haulpath::ui
