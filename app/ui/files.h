#pragma once
// File actions: New, Open, Save, Save As, recent files, dropped files, the
// "unsaved changes" prompt, error messages and the window title.
#include <string>

#include "app_state.h"
#include "haulpath/scene/barrier_import.h"

namespace haulpath::ui {

// Loads `path`; on an invalid project shows its error and keeps the scene.
bool openProject(AppState& state, const std::string& path);
bool saveProjectTo(AppState& state, const std::string& path);
// Save, or Save As when the project has no file yet.
void saveOrAsk(AppState& state);
void newProject(AppState& state);

// New, Open or Quit, after asking whether to save unsaved changes.
void requestAction(AppState& state, PendingAction action, const std::string& path = "");

// File > Import barriers: reads the drawing and asks which layers give the
// barriers and the boundary; on an unreadable drawing shows its error.
bool beginBarrierImport(AppState& state, const std::string& path);
// Reads the drawing at `path` and takes its outlines into the scene as one
// undo step; on an error shows it and changes nothing. Problems with single
// outlines go to the messages.
bool importBarriers(AppState& state, const std::string& path, const BarrierImportOptions& options);
bool applyBarrierImport(AppState& state, const std::string& path, const CadOutlines& outlines,
                        const BarrierImportOptions& options);

std::string windowTitle(const AppState& state);
void drawFileMenu(AppState& state);
void handleFileShortcuts(AppState& state);
void handleDroppedFiles(AppState& state);
// The prompt, the error dialog and the file browser; call once a frame.
void drawFileDialogs(AppState& state);

// The folder of the project file ("" when untitled).
std::string projectDirectory(const AppState& state);

}  // namespace haulpath::ui
