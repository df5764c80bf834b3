#include "calibration_tools.h"

#include <imgui.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "colours.h"

namespace haulpath::ui {

namespace {

constexpr const char* kDistancePopup = "Set scale###set_scale";

}  // namespace

std::optional<Calibration> readWorldFile(const std::string& image_path, std::string& error) {
    namespace fs = std::filesystem;
    const fs::path image(image_path);
    std::string ext = image.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    // ".png" pairs with ".pgw", ".jpg" with ".jgw": first and last letter, then 'w'.
    std::vector<fs::path> candidates;
    if (ext.size() == 4) candidates.push_back(fs::path(image).replace_extension(std::string(".") + ext[1] + ext[3] + "w"));
    if (ext == ".jpeg") candidates.push_back(fs::path(image).replace_extension(".jgw"));
    candidates.push_back(fs::path(image).replace_extension(".wld"));
    for (const fs::path& candidate : candidates) {
        std::ifstream in(candidate);
        if (!in) continue;
        double a = 0, d = 0, b = 0, e = 0, c = 0, f = 0;
        if (!(in >> a >> d >> b >> e >> c >> f) || a <= 0.0 || !std::isfinite(a)) {
            error = candidate.string() + ": not a world file (six numbers, a positive pixel size first)";
            return std::nullopt;
        }
        if (d != 0.0 || b != 0.0 || std::fabs(e + a) > 1e-9 * a) {
            error = candidate.string() + ": rotated or non-square pixels are not supported; set the scale by hand";
            return std::nullopt;
        }
        // C and F place the centre of the top-left pixel; calibration pixels count from its corner.
        Calibration calibration;
        calibration.ax_px = 0.0;
        calibration.ay_px = 0.0;
        calibration.bx_px = 100.0;
        calibration.by_px = 0.0;
        calibration.distance_m = 100.0 * a;
        calibration.origin_x_px = 0.5 - c / a;
        calibration.origin_y_px = 0.5 + f / a;
        return calibration;
    }
    return std::nullopt;
}

void setSiteImage(AppState& state, const std::string& stored_path, const std::string& resolved_path) {
    state.scene.site.image = stored_path;
    std::string error;
    if (auto calibration = readWorldFile(resolved_path, error)) {
        state.scene.site.calibration = *calibration;
        state.ui.status = "Scale and placement from the image's world file";
    } else if (!error.empty()) {
        state.ui.status = error;
    }
    state.ui.view_fitted = false;
}

void beginSetScale(AppState& state) {
    state.ui.scale_tool = ScaleTool{};
    state.ui.scale_tool.stage = ScaleTool::Stage::FirstPoint;
    state.ui.status = "Set scale: click the first of two points a known distance apart";
}

bool setScaleClick(AppState& state, Vec2 world_m) {
    ScaleTool& tool = state.ui.scale_tool;
    switch (tool.stage) {
        case ScaleTool::Stage::FirstPoint:
            tool.a_m = world_m;
            tool.stage = ScaleTool::Stage::SecondPoint;
            state.ui.status = "Set scale: click the second point";
            return true;
        case ScaleTool::Stage::SecondPoint:
            tool.b_m = world_m;
            tool.stage = ScaleTool::Stage::Distance;
            tool.distance_m = norm(tool.b_m - tool.a_m);
            tool.open_popup = true;
            return true;
        case ScaleTool::Stage::Off:
        case ScaleTool::Stage::Distance: break;
    }
    return false;
}

void drawSetScale(AppState& state, ImDrawList* draw) {
    ScaleTool& tool = state.ui.scale_tool;
    if (tool.stage == ScaleTool::Stage::Off) return;
    const View& view = state.ui.view;
    const ImVec2 a = view.worldToScreen(tool.a_m);
    const ImVec2 b = tool.stage == ScaleTool::Stage::SecondPoint ? ImGui::GetIO().MousePos : view.worldToScreen(tool.b_m);
    if (tool.stage != ScaleTool::Stage::FirstPoint) {
        draw->AddLine(a, b, colours::kHalo, 5.0f);
        draw->AddLine(a, b, IM_COL32(255, 235, 80, 255), 2.5f);
        draw->AddCircleFilled(a, 5.0f, IM_COL32(255, 235, 80, 255));
        draw->AddCircleFilled(b, 5.0f, IM_COL32(255, 235, 80, 255));
    }
    if (tool.open_popup) {
        ImGui::OpenPopup(kDistancePopup);
        tool.open_popup = false;
    }
    if (!ImGui::BeginPopupModal(kDistancePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("Distance on the ground between the two points:");
    ImGui::SetNextItemWidth(160.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::InputDouble("m", &tool.distance_m, 0.0, 0.0, "%.2f");
    recordWidget(state.ui, "set_scale.distance");
    const bool valid = tool.distance_m > 0.0 && std::isfinite(tool.distance_m);
    if (!valid) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "must be greater than 0");
    const bool apply = ImGui::Button("Apply", ImVec2(110, 0));
    recordWidget(state.ui, "set_scale.apply");
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel", ImVec2(110, 0));
    if ((apply && valid) || cancel) {
        if (apply) {
            Calibration& c = state.scene.site.calibration;
            // The two clicks as image pixels under the old calibration; the
            // origin pixel stays where it was.
            const Vec2 a_px = imagePixelFromWorld(c, tool.a_m);
            const Vec2 b_px = imagePixelFromWorld(c, tool.b_m);
            if (a_px.x_m != b_px.x_m || a_px.y_m != b_px.y_m) {
                c.ax_px = a_px.x_m;
                c.ay_px = a_px.y_m;
                c.bx_px = b_px.x_m;
                c.by_px = b_px.y_m;
                c.distance_m = tool.distance_m;
                state.ui.status = "Scale set: " + std::to_string(c.metres_per_pixel()) + " m per image pixel";
            }
        } else {
            state.ui.status.clear();
        }
        tool = ScaleTool{};
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace haulpath::ui
