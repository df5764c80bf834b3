#pragma once
// A file browser inside the app (Debian packages no native file dialog):
// folders and matching files of one directory, a name field, Open/Save.
#include <string>

#include "widgets/widget_state.h"

namespace haulpath::ui {

enum class BrowsePurpose {
    OpenProject,
    SaveProject,
    LocateImage,
    ImportBarriers,
    ExportCsv,
    ExportJson,
    ExportDxf,
    ExportReport,
    ExportImage
};

struct FileBrowser {
    bool open = false;
    bool just_opened = false;
    BrowsePurpose purpose = BrowsePurpose::OpenProject;
    std::string directory;
    std::string file_name;
    std::string error;
};

void openFileBrowser(FileBrowser& browser, BrowsePurpose purpose, const std::string& start_directory,
                     const std::string& file_name = "");

// Draws the modal while it is open; returns true, once, with the chosen path.
// `ui` receives the name field's rectangle for scripted input.
bool drawFileBrowser(FileBrowser& browser, WidgetState& ui, std::string& chosen_path);

}  // namespace haulpath::ui
