#pragma once
// The files the open project is made from: the project file, its site image
// and the drawings imported into it. No dialog writes over one of them,
// however its path is spelled (a symbolic link, a hard link, "./"), as
// haulpath-cli refuses to write over its inputs.
#include <string>
#include <vector>

#include "state/app_state.h"
#include "widgets/file_browser.h"

namespace haulpath::ui {

// Every input of the open project, each with what it is ("the project file").
// Saving the project leaves the project file out: Save As there asks to
// replace it, as onto any other file.
std::vector<KeptFile> projectInputs(const AppState& state, BrowsePurpose purpose);

// What input of the open project `path` is ("the site image"), or "".
std::string inputAt(const AppState& state, BrowsePurpose purpose, const std::string& path);

}  // namespace haulpath::ui
