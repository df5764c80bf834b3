#pragma once
// File actions: New, Open, Save, Save As, recent files, dropped files, the
// "unsaved changes" prompt, error messages and the window title.
#include <string>

#include "app_state.h"

namespace haulpath::ui {

// Loads `path`; on an invalid project shows its error and keeps the scene.
bool openProject(AppState& state, const std::string& path);
bool saveProjectTo(AppState& state, const std::string& path);
// Save, or Save As when the project has no file yet.
void saveOrAsk(AppState& state);
void newProject(AppState& state);

// New, Open or Quit, after asking whether to save unsaved changes.
void requestAction(AppState& state, PendingAction action, const std::string& path = "");

std::string windowTitle(const AppState& state);
void drawFileMenu(AppState& state);
void handleFileShortcuts(AppState& state);
void handleDroppedFiles(AppState& state);
// The prompt, the error dialog and the file browser; call once a frame.
void drawFileDialogs(AppState& state);

// The folder of the project file ("" when untitled).
std::string projectDirectory(const AppState& state);

}  // namespace haulpath::ui
