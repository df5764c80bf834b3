#pragma once
// A project's life in the window: New, Open, Save, Save As, the actions held
// back by the "unsaved changes" prompt, and the window title.
#include <string>

#include "state/app_state.h"

namespace haulpath::ui {

// Loads `path`; on an invalid project shows its error and keeps the scene.
bool openProject(AppState& state, const std::string& path);
bool saveProjectTo(AppState& state, const std::string& path);
// Save, or Save As when the project has no file yet.
void saveOrAsk(AppState& state);
void newProject(AppState& state);

// New, Open or Quit, after asking whether to save unsaved changes.
void requestAction(AppState& state, PendingAction action, const std::string& path = "");
// Carries out New, Open or Quit now (the prompt was answered, or not needed).
void runAction(AppState& state, PendingAction action, const std::string& path);

std::string windowTitle(const AppState& state);

// The folder of the project file ("" when untitled).
std::string projectDirectory(const AppState& state);

// Settings are a convenience: a failure to write them is told on the status
// line, after what was done. "" when they were written.
std::string settingsNote(AppState& state);

}  // namespace haulpath::ui
