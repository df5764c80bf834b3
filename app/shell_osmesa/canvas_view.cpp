#include "canvas_view.h"

#include <imgui.h>

#include "panels/site_canvas.h"
#include "haulpath/io/image_path.h"

namespace haulpath::shell {

void drawCanvasView(ui::AppState& state) {
    ui::syncSiteImage(state.site_image,
                      resolve_image_path(state.doc.scene().site.image, project_directory(state.doc.path)),
                      state.textures);
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(display, ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    // No background: the renderer clears to the canvas colour, as in the app.
    ImGui::Begin("Canvas view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoInputs |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
    ui::CanvasOptions options;
    options.interactive = false;
    ui::drawCanvas(state, options);
    ImGui::End();
    ImGui::PopStyleVar(2);
}

}  // namespace haulpath::shell
