#pragma once
// File > Export: the results as CSV or JSON, the layout as DXF, the client
// report as HTML, the same files `haulpath-cli export` and `report` write.
#include <string>
#include <vector>

#include "state/app_state.h"
#include "widgets/file_browser.h"

namespace haulpath::ui {

// The files File > Export writes beside the project, each with the suffix its
// name takes after the project's, so that no export lands on the project file.
struct ExportKind {
    BrowsePurpose purpose;
    const char* label;
    const char* suffix;
};
const std::vector<ExportKind>& exportKinds();

// The project file's name without its folder and extension ("site" when untitled).
std::string projectStem(const AppState& state);

// True for the file browser's export purposes.
bool isExport(BrowsePurpose purpose);

// Writes the export to `path` atomically; on failure the error goes to the
// error dialog and nothing is left at `path`. The open project's own file is
// refused, whatever the spelling. True on success.
bool exportTo(AppState& state, BrowsePurpose purpose, const std::string& path);

// The client report of the scene as it is now, as File > Export writes it.
std::string exportedReport(AppState& state);

}  // namespace haulpath::ui
