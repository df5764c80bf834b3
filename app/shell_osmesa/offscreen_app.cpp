#include "offscreen_app.h"

#include <imgui.h>

#include "window/app_ui.h"
#include "canvas_view.h"
#include "haulpath/io/project_file.h"
#include "widgets/keys.h"
#include "widgets/theme.h"

namespace haulpath::shell {

ImGuiContextOwner::ImGuiContextOwner() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ui::applyTheme();
    ui::keys::mapImGuiKeys();
    ImGuiIO& io = ImGui::GetIO();
    // A fixed clock: every run draws the same frames.
    io.DeltaTime = 1.0f / 60.0f;
}

ImGuiContextOwner::~ImGuiContextOwner() { ImGui::DestroyContext(); }

OffscreenApp::OffscreenApp(int width_px, int height_px) : renderer_(width_px, height_px) {
    state.textures = renderer_.textures();
}

OffscreenApp::~OffscreenApp() { ui::releaseTextures(state); }

std::vector<std::string> OffscreenApp::open(const std::string& project_path) {
    // The core's loader gives the clear error; the app's open would only show it in a dialog.
    const LoadedProject project = load_project(project_path);
    ui::initApp(state, project_path, "");
    return project.warnings;
}

void drawFrame(ui::AppState& state, FrameKind kind) {
    if (kind == FrameKind::App) {
        ui::drawApp(state);
    } else {
        drawCanvasView(state);
    }
}

Rgba8Image OffscreenApp::render(FrameKind kind, int frames) {
    for (int i = 1; i < frames; ++i) {
        ImGui::NewFrame();
        drawFrame(state, kind);
        ImGui::Render();
    }
    ImGui::NewFrame();
    drawFrame(state, kind);
    ImGui::Render();
    return renderer_.render();
}

}  // namespace haulpath::shell
