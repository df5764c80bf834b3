#pragma once
// File > Export: the results as CSV or JSON, the layout as DXF, the client
// report as HTML, the same files `haulpath-cli export` and `report` write.
#include <string>

#include "app_state.h"
#include "file_browser.h"

namespace haulpath::ui {

// The Export submenu of the File menu; opens the file browser for the choice.
void drawExportMenu(AppState& state);

// True for the file browser's export purposes.
bool isExport(BrowsePurpose purpose);

// Writes the export to `path` atomically; on failure the error goes to the
// error dialog and nothing is left at `path`. The open project's own file is
// refused, whatever the spelling. True on success.
bool exportTo(AppState& state, BrowsePurpose purpose, const std::string& path);

// The client report of the scene as it is now, as File > Export writes it.
std::string exportedReport(AppState& state);

}  // namespace haulpath::ui
