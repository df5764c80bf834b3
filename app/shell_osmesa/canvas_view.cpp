#include "canvas_view.h"

#include <imgui.h>

#include <string>

#include "backdrop.h"
#include "canvas.h"
#include "colours.h"
#include "files.h"
#include "haulpath/solve.h"
#include "handles.h"
#include "path_drawing.h"

namespace haulpath::shell {

namespace {

bool showsTurntable(ui::VariantShown v) { return v != ui::VariantShown::Reverse; }
bool showsReverse(ui::VariantShown v) { return v != ui::VariantShown::Turntable; }

// The app's handles, drawn on copies of the poses: the same marks the user
// edits, with nothing to edit.
void drawPoint(const char* id, Pose pose, const ui::View& view, const ui::HandleStyle& style, const std::string& label,
               ImDrawList* draw) {
    ui::HandleDrag unused;
    ui::directedPointHandle(id, pose, view, style, unused);
    if (label.empty()) return;
    const ImVec2 p = view.worldToScreen(pose.position());
    ui::drawLabel(draw, ImVec2(p.x + 12.0f, p.y + 8.0f), ui::colours::kText, label.c_str());
}

void drawPoints(const ui::AppState& state, const std::vector<int>& colour_of_route, ImDrawList* draw) {
    const Scene& scene = state.scene;
    const ui::View& view = state.ui.view;
    for (std::size_t i = 0; i < scene.pairs.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        ui::HandleStyle entry;
        entry.fill = ui::colours::kEntry;
        drawPoint("entry", scene.pairs[i].entry, view, entry, scene.pairs[i].name + " in", draw);
        ui::HandleStyle exit;
        exit.fill = ui::colours::kExit;
        drawPoint("exit", scene.pairs[i].exit, view, exit, scene.pairs[i].name + " out", draw);
        ImGui::PopID();
    }
    for (std::size_t i = 0; i < scene.dumps.size(); ++i) {
        ImGui::PushID(1000000 + static_cast<int>(i));
        ui::HandleStyle style;
        style.fill = ui::colours::kDump;
        style.shape = ui::HandleShape::Square;
        drawPoint("dump", scene.dumps[i].pose, view, style, scene.dumps[i].name, draw);
        ImGui::PopID();
    }
    if (!showsReverse(state.ui.variant)) return;
    for (std::size_t r = 0; r < state.solution.routes.size(); ++r) {
        const RouteResult& route = state.solution.routes[r];
        if (!route.error.empty()) continue;
        ImGui::PushID(2000000 + static_cast<int>(r));
        ui::HandleStyle style;
        style.fill = ui::colours::route(colour_of_route[r]);
        style.shape = ui::HandleShape::Diamond;
        style.radius_px = 6.0f;
        style.arm_px = 30.0f;
        style.hollow = !route.reverse.reverse_point_pinned;
        drawPoint("reverse_point", route.reverse.reverse_point, view, style, "", draw);
        ImGui::PopID();
    }
}

}  // namespace

void drawCanvasView(ui::AppState& state) {
    ui::syncSiteImage(state.site_image, ui::resolveImagePath(state.scene.site.image, ui::projectDirectory(state)),
                      state.textures);
    state.solution = solve(state.scene);

    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(display, ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    // No background: the renderer clears to the canvas colour, as in the app.
    ImGui::Begin("Canvas view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoInputs |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
    ui::UiState& ui = state.ui;
    ui.view.setViewport(ImGui::GetCursorScreenPos(), display);
    if (!ui.view_fitted) {
        ui::fitSite(state);
        ui.view_fitted = true;
    }
    ImDrawList* draw = ImGui::GetWindowDrawList();

    const bool image_shown = state.site_image.texture != nullptr;
    if (image_shown) ui::drawSiteImage(draw, ui.view, state.site_image, state.scene.site.calibration);
    if (!image_shown || ui.show_grid) ui::drawGrid(draw, ui.view);
    if (showsTurntable(ui.variant)) {
        for (const auto& dump : state.scene.dumps) ui::drawTurntable(draw, ui.view, dump, state.scene.turntable);
    }

    const std::vector<int> colour_of_route = ui::routeColourIndices(state.scene, state.solution);
    const int selected = ui::findRoute(state.solution, ui.selected_route);
    ui::PathHit no_hover;
    const ImVec2 nowhere(-1e9f, -1e9f);
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t r = 0; r < state.solution.routes.size(); ++r) {
            const bool is_selected = static_cast<int>(r) == selected;
            if (is_selected != (pass == 1)) continue;
            ui::RouteDrawStyle style;
            style.colour = ui::colours::route(colour_of_route[r]);
            style.selected = is_selected;
            style.dimmed = selected >= 0 && !is_selected;
            style.arrows = ui.show_arrows;
            ui::drawRoute(draw, ui.view, state.solution.routes[r], static_cast<int>(r), ui.variant, style, nowhere,
                          no_hover);
        }
    }
    drawPoints(state, colour_of_route, draw);
    ui::drawLegend(draw, ui.view, state.solution, colour_of_route);
    ui::drawScaleBar(draw, ui.view);
    ui::drawNorthArrow(draw, ui.view);

    ImGui::End();
    ImGui::PopStyleVar(2);
}

}  // namespace haulpath::shell
