#pragma once
// Everything the app holds between frames. Every shell owns one AppState and
// calls drawApp(state) between ImGui::NewFrame and ImGui::Render.
#include <string>
#include <vector>

#include "document.h"
#include "file_state.h"
#include "settings.h"
#include "site_image.h"
#include "texture.h"
#include "ui_state.h"

namespace haulpath::ui {

struct AppState {
    Document doc;                   // the scene, its solution and its history
    UiState ui;
    FileState files;
    SiteImage site_image;
    Settings settings;
    TextureUploader textures;       // from the shell; empty in tests
    std::string config_dir;         // settings and recovery copies; "" keeps nothing
    std::string demo_project_path;  // offered in the File menu
    std::string cli_path;           // haulpath-cli, which draws exported images; "" when not found
    std::string browser_opener = "/usr/bin/xdg-open";  // opens a page for File > Print report
    std::vector<std::string> dropped_paths;  // files dropped on the window, handled next frame
    bool quit_confirmed = false;    // the user quit (and answered any prompt): the shell may exit
};

}  // namespace haulpath::ui
