#pragma once
// The whole app off-screen: its own ImGui context with the app's theme and
// font, an OSMesa renderer, and the app's state. `haulpath-cli render` and the
// rendered-image tests draw frames through it.
#include <string>
#include <vector>

#include "state/app_state.h"
#include "image.h"
#include "offscreen_renderer.h"

namespace haulpath::shell {

enum class FrameKind {
    App,     // the whole window as the app shows it
    Canvas,  // the site and paths alone (canvas_view.h)
};

// Tables settle their column widths over a frame or two; the third frame is stable.
constexpr int kSettleFrames = 3;

// Owns an ImGui context; the first member, so it outlives the renderer.
class ImGuiContextOwner {
public:
    ImGuiContextOwner();
    ~ImGuiContextOwner();
    ImGuiContextOwner(const ImGuiContextOwner&) = delete;
    ImGuiContextOwner& operator=(const ImGuiContextOwner&) = delete;
};

class OffscreenApp {
public:
    OffscreenApp(int width_px, int height_px);
    ~OffscreenApp();
    OffscreenApp(const OffscreenApp&) = delete;
    OffscreenApp& operator=(const OffscreenApp&) = delete;

    // Loads the project; throws haulpath::ProjectError when it is invalid and
    // returns its warnings. Keeps no settings and no recovery copies.
    std::vector<std::string> open(const std::string& project_path);

    // Draws `frames` frames and returns the last.
    Rgba8Image render(FrameKind kind, int frames = kSettleFrames);

    ui::AppState state;

private:
    ImGuiContextOwner imgui_;
    OffscreenRenderer renderer_;
};

// Draws one frame of `kind`, between ImGui::NewFrame and ImGui::Render.
void drawFrame(ui::AppState& state, FrameKind kind);

}  // namespace haulpath::shell
