#include "canvas/tools/calibration_tools.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "canvas/backdrop.h"
#include "widgets/colours.h"
#include "widgets/typed_number.h"
#include "haulpath/io/image_placement.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/scene_edits.h"
#include "haulpath/scene/site_grid.h"

namespace haulpath::ui {

namespace {

constexpr const char* kDistancePopup = "Set scale###set_scale";
constexpr const char* kOriginPopup = "Set origin###set_origin";

std::string metres_text(double value_m) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f", value_m);
    return text;
}

// The dialog's answer: the grid coordinates typed, applied to the point clicked.
void applyGridCoordinates(Document& doc, CanvasState& ui, const FrameTool& tool, Vec2 grid_m) {
    Scene placed = doc.scene();
    const Vec2 was_grid_m = grid_from_site(placed.site, tool.from_m);
    if (const auto problem = place_in_grid(placed, tool.from_m, grid_m)) {
        ui.status = "Set origin: " + *problem;
        return;
    }
    doc.edit(kAllParts, [&](Scene& s) { s = placed; });
    // The view keeps showing the same ground: the point clicked may be held
    // at another position now.
    ui.view.setCentre(ui.view.centre() + (site_from_grid(placed.site, grid_m) - tool.from_m));
    char text[200];
    std::snprintf(text, sizeof text, "Origin set: the point clicked is %s; every coordinate moved by %.3f m east, %.3f m north",
                  grid_text(grid_m).c_str(), grid_m.x_m - was_grid_m.x_m, grid_m.y_m - was_grid_m.y_m);
    ui.status = text;
}

}  // namespace

void setSiteImage(Document& doc, CanvasState& ui, const std::string& stored_path, const std::string& resolved_path) {
    const ImagePlacement world = read_image_placement(resolved_path);
    // A GeoTIFF's geotransform or a world file places the image in the
    // site's grid (its origin pixel is the grid's zero): a site still worked
    // from the grid's zero takes an origin near an image in a survey grid,
    // and the origin pixel is then the pixel at the site's origin.
    Scene placed = doc.scene();
    placed.site.image = stored_path;
    std::optional<Vec2> origin_set;
    if (world.calibration) {
        const Calibration& grid = *world.calibration;
        if (placed.site.origin == Vec2{}) {
            std::vector<Vec2> positions{world_from_image_pixel(grid, 0.0, 0.0)};
            const Scene in_grid = scene_in_grid(placed);
            for (const EntryExitPair& pair : in_grid.pairs) positions.push_back(pair.entry.position());
            for (const DumpPoint& dump : in_grid.dumps) positions.push_back(dump.pose.position());
            const Vec2 origin = origin_for(positions);
            if (origin != Vec2{} && !set_site_origin(placed, origin)) origin_set = origin;
        }
        Calibration calibration = grid;
        const Vec2 at_px = image_pixel_from_world(grid, placed.site.origin);
        calibration.origin_x_px = at_px.x_m;
        calibration.origin_y_px = at_px.y_m;
        placed.site.calibration = calibration;
    }
    doc.edit(origin_set ? kAllParts : kSitePart, [&](Scene& s) {
        if (origin_set) {
            s = placed;
        } else {
            s.site.image = placed.site.image;
            s.site.calibration = placed.site.calibration;
        }
    });
    if (world.calibration) {
        ui.status = "Scale and placement from the image's " +
                    std::string(world.source == ImagePlacement::Source::WorldFile ? "world file" : "geotransform");
        if (!world.crs.empty()) ui.status += " (" + world.crs + ")";
        if (origin_set) ui.status += "; the site is worked from an origin near it, " + grid_text(*origin_set);
    } else if (!world.error.empty()) {
        ui.status = world.error;
    }
    ui.view_fitted = false;
}

void beginSetScale(CanvasState& ui, ScaleTool& tool) {
    tool = ScaleTool{};
    tool.stage = ScaleTool::Stage::FirstPoint;
    ui.status = "Set scale: click the first of two points a known distance apart";
}

bool setScaleClick(CanvasState& ui, ScaleTool& tool, Vec2 world_m) {
    switch (tool.stage) {
        case ScaleTool::Stage::FirstPoint:
            tool.a_m = world_m;
            tool.stage = ScaleTool::Stage::SecondPoint;
            ui.status = "Set scale: click the second point";
            return true;
        case ScaleTool::Stage::SecondPoint:
            tool.b_m = world_m;
            tool.stage = ScaleTool::Stage::Distance;
            char text[32];
            std::snprintf(text, sizeof text, "%.2f", norm(tool.b_m - tool.a_m));
            tool.distance_text = text;
            tool.open_popup = true;
            return true;
        case ScaleTool::Stage::Off:
        case ScaleTool::Stage::Distance: break;
    }
    return false;
}

void drawSetScale(ImDrawList* draw, Document& doc, CanvasState& ui, ScaleTool& tool) {
    if (tool.stage == ScaleTool::Stage::Off) return;
    const View& view = ui.view;
    const ImVec2 a = view.worldToScreen(tool.a_m);
    const ImVec2 b = tool.stage == ScaleTool::Stage::SecondPoint ? ImGui::GetIO().MousePos : view.worldToScreen(tool.b_m);
    if (tool.stage != ScaleTool::Stage::FirstPoint) {
        draw->AddLine(a, b, colours::kHalo, 5.0f);
        draw->AddLine(a, b, IM_COL32(255, 235, 80, 255), 2.5f);
        draw->AddCircleFilled(a, 5.0f, IM_COL32(255, 235, 80, 255));
        draw->AddCircleFilled(b, 5.0f, IM_COL32(255, 235, 80, 255));
        // The line's length, live, in image pixels and under the scale as it is.
        const Calibration& c = doc.scene().site.calibration;
        const Vec2 b_m = view.screenToWorld(b);
        const Vec2 a_px = image_pixel_from_world(c, tool.a_m), b_px = image_pixel_from_world(c, b_m);
        char text[96];
        std::snprintf(text, sizeof text, "%.1f px on the image, %.2f m at the present scale", norm(b_px - a_px),
                      norm(b_m - tool.a_m));
        drawLabel(draw, ImVec2(b.x + 12.0f, b.y + 10.0f), IM_COL32(255, 235, 80, 255), text);
    }
    if (tool.open_popup) {
        ImGui::OpenPopup(kDistancePopup);
        tool.open_popup = false;
    }
    if (!ImGui::BeginPopupModal(kDistancePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("Distance on the ground between the two points:");
    ImGui::SetNextItemWidth(160.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::InputText("m", &tool.distance_text, ImGuiInputTextFlags_AutoSelectAll);
    recordWidget(ui, "set_scale.distance");
    const TypedNumber typed = parseTypedNumber(tool.distance_text);
    const bool valid = typed.ok && limits::kCalibrationDistanceM.contains(typed.value);
    if (!typed.ok) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", typed.problem.c_str());
    } else if (!valid) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "must be %s",
                           limits::kCalibrationDistanceM.text().c_str());
    }
    // Enter applies, as the button does.
    const bool enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false);
    const bool apply = ImGui::Button("Apply", ImVec2(110, 0)) || enter;
    recordWidget(ui, "set_scale.apply");
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel", ImVec2(110, 0));
    if ((apply && valid) || cancel) {
        if (apply) {
            Calibration c = doc.scene().site.calibration;
            // The two clicks as image pixels under the old calibration; the
            // origin pixel stays where it was.
            const Vec2 a_px = image_pixel_from_world(c, tool.a_m);
            const Vec2 b_px = image_pixel_from_world(c, tool.b_m);
            const bool on_image = limits::kPixel.contains(a_px.x_m) && limits::kPixel.contains(a_px.y_m) &&
                                  limits::kPixel.contains(b_px.x_m) && limits::kPixel.contains(b_px.y_m);
            if (!on_image) {
                ui.status = "Set scale: click two points on or near the image";
            } else if (a_px.x_m != b_px.x_m || a_px.y_m != b_px.y_m) {
                c.ax_px = a_px.x_m;
                c.ay_px = a_px.y_m;
                c.bx_px = b_px.x_m;
                c.by_px = b_px.y_m;
                c.distance_m = typed.value;
                doc.edit(kSitePart, [&](Scene& s) { s.site.calibration = c; });
                ui.status = "Scale set: " + std::to_string(c.metres_per_pixel()) + " m per image pixel";
                ui.view_fitted = false;  // the image's extent changed: show it whole
            }
        } else {
            ui.status.clear();
        }
        tool = ScaleTool{};
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void beginSetOrigin(CanvasState& ui, FrameTool& tool) {
    tool = FrameTool{};
    tool.stage = FrameTool::Stage::Origin;
    ui.status = "Set origin: click a point, then type its east and north in the site's grid (Esc cancels)";
}

void beginSetNorth(CanvasState& ui, FrameTool& tool) {
    tool = FrameTool{};
    tool.stage = FrameTool::Stage::NorthFrom;
    ui.status = "Set north: click a point, then a point due (true) north of it (Esc cancels)";
}

double northFromLineDeg(Vec2 from_m, Vec2 to_m) {
    const Vec2 d = to_m - from_m;
    // A bearing: clockwise from the grid's north (+y), towards east (+x).
    double deg = std::atan2(d.x_m, d.y_m) * 180.0 / kPi;
    if (deg <= -180.0) deg += 360.0;
    return deg;
}

bool frameToolClick(Document& doc, CanvasState& ui, FrameTool& tool, Vec2 world_m) {
    switch (tool.stage) {
        case FrameTool::Stage::Off: return false;
        case FrameTool::Stage::Origin: {
            // Offered as the grid has it now: the user types the survey's.
            const Vec2 grid_m = grid_from_site(doc.scene().site, world_m);
            tool.from_m = world_m;
            tool.east_text = metres_text(grid_m.x_m);
            tool.north_text = metres_text(grid_m.y_m);
            tool.stage = FrameTool::Stage::Coordinates;
            tool.open_popup = true;
            ui.status = "Set origin: type the point's east and north in the site's grid; (0, 0) makes it the origin";
            return true;
        }
        case FrameTool::Stage::Coordinates: return true;  // the dialog is open
        case FrameTool::Stage::NorthFrom:
            tool.from_m = world_m;
            tool.stage = FrameTool::Stage::NorthTo;
            ui.status = "Set north: click a point due (true) north of the first";
            return true;
        case FrameTool::Stage::NorthTo: {
            tool.stage = FrameTool::Stage::Off;
            if (world_m == tool.from_m) {
                ui.status = "Set north: the two points are one; click two points apart";
                return true;
            }
            const double north_deg = northFromLineDeg(tool.from_m, world_m);
            doc.edit(kSitePart, [&](Scene& s) { s.site.north_deg = north_deg; });
            char text[96];
            std::snprintf(text, sizeof text, "True north set: %.1f\xc2\xb0 on the grid", north_deg);
            ui.status = text;
            return true;
        }
    }
    return false;
}

namespace {

// The mark on the point clicked and the dialog for its grid coordinates.
void drawGridCoordinates(ImDrawList* draw, Document& doc, CanvasState& ui, FrameTool& tool) {
    const ImVec2 at = ui.view.worldToScreen(tool.from_m);
    draw->AddCircle(at, 8.0f, colours::kHalo, 0, 4.0f);
    draw->AddCircle(at, 8.0f, IM_COL32(255, 235, 80, 255), 0, 2.0f);
    if (tool.open_popup) {
        ImGui::OpenPopup(kOriginPopup);
        tool.open_popup = false;
    }
    if (!ImGui::BeginPopupModal(kOriginPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("The point clicked, in the site's grid (its survey coordinates):");
    const auto field = [&](const char* label, std::string& text, const char* name) {
        ImGui::SetNextItemWidth(200.0f);
        ImGui::InputText(label, &text, ImGuiInputTextFlags_AutoSelectAll);
        recordWidget(ui, name);
        const TypedNumber typed = parseTypedNumber(text);
        if (!typed.ok) {
            ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", typed.problem.c_str());
        } else if (!limits::kGridCoordinateM.contains(typed.value)) {
            ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "must be %s", limits::kGridCoordinateM.text().c_str());
        }
        return typed.ok && limits::kGridCoordinateM.contains(typed.value) ? std::optional<double>(typed.value)
                                                                          : std::nullopt;
    };
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const std::optional<double> east_m = field("east (m)", tool.east_text, "set_origin.east");
    const std::optional<double> north_m = field("north (m)", tool.north_text, "set_origin.north");
    ImGui::TextDisabled("Everything keeps its place on the image; (0, 0) makes the point the origin.");
    const bool enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false);
    const bool apply = ImGui::Button("Apply", ImVec2(110, 0)) || enter;
    recordWidget(ui, "set_origin.apply");
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel", ImVec2(110, 0)) ||
                        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
    recordWidget(ui, "set_origin.cancel");
    if ((apply && east_m && north_m) || cancel) {
        if (cancel) {
            ui.status.clear();
        } else {
            applyGridCoordinates(doc, ui, tool, {*east_m, *north_m});
        }
        tool = FrameTool{};
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace

void drawFrameTool(ImDrawList* draw, Document& doc, CanvasState& ui, FrameTool& tool) {
    if (tool.stage == FrameTool::Stage::Off) return;
    if (tool.stage == FrameTool::Stage::Coordinates) {
        drawGridCoordinates(draw, doc, ui, tool);
        return;
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
        tool = FrameTool{};
        ui.status.clear();
        return;
    }
    if (tool.stage != FrameTool::Stage::NorthTo) return;
    const View& view = ui.view;
    const ImVec2 a = view.worldToScreen(tool.from_m);
    const ImVec2 b = ImGui::GetIO().MousePos;
    draw->AddLine(a, b, colours::kHalo, 5.0f);
    draw->AddLine(a, b, IM_COL32(255, 235, 80, 255), 2.5f);
    draw->AddCircleFilled(a, 5.0f, IM_COL32(255, 235, 80, 255));
    char text[64];
    std::snprintf(text, sizeof text, "north at %.1f\xc2\xb0 on the grid",
                  northFromLineDeg(tool.from_m, view.screenToWorld(b)));
    drawLabel(draw, ImVec2(b.x + 12.0f, b.y + 10.0f), IM_COL32(255, 235, 80, 255), text);
}

}  // namespace haulpath::ui
