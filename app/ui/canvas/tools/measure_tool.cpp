#include "canvas/tools/measure_tool.h"

#include <cmath>
#include <cstdio>

#include "canvas/backdrop.h"
#include "widgets/colours.h"
#include "canvas/handles.h"
#include "widgets/keys.h"
#include "canvas/outline_drawing.h"

namespace haulpath::ui {

namespace {

// A press and release nearer than this is a click, not a drag.
constexpr float kClickPx = 3.0f;
constexpr ImU32 kTape = IM_COL32(120, 230, 255, 255);

Vec2 cursorWorld(const CanvasState& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    const Vec2 at_m = ui.view.screenToWorld(io.MousePos);
    // Snapped as a Ctrl-drag of a point is, onto a point or the grid.
    return io.KeyCtrl ? snappedPosition(at_m, Vec2{NAN, NAN}, ui.view, ui.drag) : at_m;
}

}  // namespace

double trueBearingDeg(double grid_bearing_deg, double north_deg) {
    const double deg = std::fmod(grid_bearing_deg - north_deg, 360.0);
    return deg < 0.0 ? deg + 360.0 : deg;
}

std::string measureText(Vec2 a_m, Vec2 b_m, double north_deg) {
    const Vec2 d = b_m - a_m;
    const double length_m = norm(d);
    char text[128];
    if (length_m == 0.0) {
        std::snprintf(text, sizeof text, "0.00 m");
    } else {
        const double bearing_deg = bearing_deg_from_heading(std::atan2(d.y_m, d.x_m));
        std::snprintf(text, sizeof text, "%.2f m, bearing %.1f\xc2\xb0  (east %.2f m, north %.2f m)", length_m,
                      bearing_deg, d.x_m, d.y_m);
        if (north_deg != 0.0) {
            const std::string grid = text;
            std::snprintf(text, sizeof text, "%s, true bearing %.1f\xc2\xb0", grid.c_str(),
                          trueBearingDeg(bearing_deg, north_deg));
        }
    }
    return text;
}

void toggleMeasure(CanvasState& ui, MeasureTool& tool) {
    const bool on = !tool.active;
    tool = MeasureTool{};
    tool.active = on;
    ui.status = on ? "Measure: click two points, or drag from one to the other; Ctrl snaps, Esc ends" : "";
}

bool measureInput(CanvasState& ui, MeasureTool& tool, bool background_hovered) {
    if (!tool.active) return false;
    if (ImGui::IsKeyPressed(keys::kEscape, false)) {
        tool = MeasureTool{};
        ui.status.clear();
        return true;
    }
    const ImGuiIO& io = ImGui::GetIO();
    if (background_hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (!tool.has_a || tool.has_b) {
            tool.a_m = cursorWorld(ui);
            tool.has_a = true;
            tool.has_b = false;
            tool.press_px = io.MousePos;
            tool.pressed = true;
        } else {
            // The second click of a click-click measurement.
            tool.b_m = cursorWorld(ui);
            tool.has_b = true;
        }
        return true;
    }
    if (tool.pressed && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
        tool.pressed = false;
        const float dx = io.MousePos.x - tool.press_px.x, dy = io.MousePos.y - tool.press_px.y;
        if (dx * dx + dy * dy > kClickPx * kClickPx) {
            tool.b_m = cursorWorld(ui);
            tool.has_b = true;
        }
        return true;
    }
    return tool.pressed || background_hovered;
}

void drawMeasure(ImDrawList* draw, const CanvasState& ui, const MeasureTool& tool, double north_deg) {
    if (!tool.active || !tool.has_a) return;
    const View& view = ui.view;
    const Vec2 b_m = tool.has_b ? tool.b_m : cursorWorld(ui);
    strokeWorldSegment(draw, view, tool.a_m, b_m, colours::kHalo, 5.0f);
    strokeWorldSegment(draw, view, tool.a_m, b_m, kTape, 2.0f);
    const ImVec2 lo = view.origin(), hi(lo.x + view.size().x, lo.y + view.size().y);
    const auto shown = [&](const ScreenPoint& p) {
        return p.x_px >= lo.x && p.x_px <= hi.x && p.y_px >= lo.y && p.y_px <= hi.y;
    };
    const ScreenPoint a = view.worldToScreenExact(tool.a_m), b = view.worldToScreenExact(b_m);
    const auto at = [](const ScreenPoint& p) { return ImVec2(static_cast<float>(p.x_px), static_cast<float>(p.y_px)); };
    if (shown(a)) draw->AddCircleFilled(at(a), 4.5f, kTape);
    if (shown(b)) draw->AddCircleFilled(at(b), 4.5f, kTape);
    // The label by the middle of the line, or by the end in view when the
    // middle is off the screen.
    const ScreenPoint mid{0.5 * (a.x_px + b.x_px), 0.5 * (a.y_px + b.y_px)};
    const ScreenPoint label = shown(mid) ? mid : shown(b) ? b : a;
    if (!shown(label)) return;
    const std::string text = measureText(tool.a_m, b_m, north_deg);
    drawLabel(draw, ImVec2(at(label).x + 10.0f, at(label).y + 8.0f), kTape, text.c_str());
}

}  // namespace haulpath::ui
