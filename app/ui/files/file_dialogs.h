#pragma once
// The file dialogs and what starts them without a menu: the "unsaved changes"
// prompt, the error dialog, the file browser and what its choice does, files
// dropped on the window, and the file shortcuts.
#include "state/app_state.h"

namespace haulpath::ui {

void handleFileShortcuts(AppState& state);
void handleDroppedFiles(AppState& state);
// The prompt, the error dialog, the layer chooser and the file browser; call
// once a frame.
void drawFileDialogs(AppState& state);

}  // namespace haulpath::ui
