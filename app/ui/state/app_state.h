#pragma once
// Everything the app holds between frames. Every shell owns one AppState and
// calls drawApp(state) between ImGui::NewFrame and ImGui::Render.
#include <string>
#include <vector>

#include "canvas/route_layer.h"
#include "canvas/site_image.h"
#include "document/derived.h"
#include "document/document.h"
#include "document/settings.h"
#include "state/file_state.h"
#include "state/ui_state.h"
#include "widgets/cached_layer.h"
#include "widgets/texture.h"

namespace haulpath::ui {

struct AppState {
    Document doc;                   // the scene, its solution and its history
    Derived derived;                // what is worked out from doc, kept until it changes
    UiState ui;
    FileState files;
    SiteImage site_image;
    MadeTexture hatch_pattern;      // the barriers' hatching (canvas/outline_drawing.h)
    Settings settings;
    TextureUploader textures;       // from the shell; empty in tests
    LayerPainter layer_painter;     // from the shell; empty in tests and off-screen
    RouteLayer route_layer;         // the canvas's routes an edit has not moved (canvas/route_layer.h)
    std::string config_dir;         // settings and recovery copies; "" keeps nothing
    std::string demo_project_path;  // offered in the File menu
    std::string cli_path;           // haulpath-cli, which draws exported images; "" when not found
    std::string browser_opener = "/usr/bin/xdg-open";  // opens a page for File > Print report
    std::vector<std::string> dropped_paths;  // files dropped on the window, handled next frame
    bool quit_confirmed = false;    // the user quit (and answered any prompt): the shell may exit
};

}  // namespace haulpath::ui
