#include "speed_profile.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "backdrop.h"
#include "canvas.h"
#include "colours.h"

namespace haulpath::ui {

namespace {

constexpr double kKmhPerMps = 3.6;

struct Plot {
    ImVec2 lo, hi;           // plot area on screen
    double time_max_s = 1.0;
    double speed_max_kmh = 1.0;
    double speed_min_kmh = 0.0;  // negative: reverse

    ImVec2 at(double time_s, double speed_kmh) const {
        const float x = lo.x + static_cast<float>(time_s / time_max_s) * (hi.x - lo.x);
        const float y = hi.y - static_cast<float>((speed_kmh - speed_min_kmh) / (speed_max_kmh - speed_min_kmh)) * (hi.y - lo.y);
        return ImVec2(x, y);
    }
};

ImU32 phaseColour(const Phase& phase) {
    if (phase.gear == Gear::Reverse && phase.kind != PhaseKind::Decelerate) return IM_COL32(190, 95, 50, 255);
    switch (phase.kind) {
        case PhaseKind::Accelerate: return IM_COL32(50, 100, 170, 255);
        case PhaseKind::Cruise: return IM_COL32(55, 60, 72, 255);
        case PhaseKind::Decelerate: return IM_COL32(150, 125, 30, 255);
        case PhaseKind::Rotate: return IM_COL32(110, 60, 160, 255);
        case PhaseKind::Tip: return IM_COL32(40, 120, 65, 255);
    }
    return 0;
}

const char* phaseLabel(const Phase& phase) {
    if (phase.gear == Gear::Reverse && phase.kind != PhaseKind::Decelerate) return "reverse";
    switch (phase.kind) {
        case PhaseKind::Accelerate: return "accel.";
        case PhaseKind::Cruise: return "cruise";
        case PhaseKind::Decelerate: return "decel.";
        case PhaseKind::Rotate: return "rotate";
        case PhaseKind::Tip: return "tip";
    }
    return "";
}

double signedKmh(const Phase& phase, double speed_mps) {
    return (phase.gear == Gear::Reverse ? -speed_mps : speed_mps) * kKmhPerMps;
}

// Speed is linear in time within every phase (constant accelerations).
// Phases as a strip of labelled bands between `strip_top` and `strip_bottom`.
void drawCurve(ImDrawList* draw, const Plot& plot, const std::vector<Phase>& phases, ImU32 colour, float strip_top,
               float strip_bottom) {
    double time_s = 0.0;
    std::vector<ImVec2> points;
    for (const Phase& phase : phases) {
        const ImVec2 a = plot.at(time_s, signedKmh(phase, phase.start_speed_mps));
        const ImVec2 b = plot.at(time_s + phase.duration_s, signedKmh(phase, phase.end_speed_mps));
        if (phase.duration_s > 0.0) {
            draw->AddRectFilled(ImVec2(a.x, strip_top), ImVec2(b.x, strip_bottom), phaseColour(phase));
            draw->AddLine(ImVec2(a.x, strip_top), ImVec2(a.x, strip_bottom), IM_COL32(20, 22, 28, 255));
            const char* label = phaseLabel(phase);
            const float width = ImGui::CalcTextSize(label).x;
            if (b.x - a.x > width + 4.0f) {
                draw->AddText(ImVec2(0.5f * (a.x + b.x - width), strip_top + 1.0f), colours::kText, label);
            }
        }
        points.push_back(a);
        points.push_back(b);
        time_s += phase.duration_s;
    }
    if (points.size() >= 2) draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, 0, 2.5f);
}

double totalTimeS(const std::vector<Phase>& phases) {
    double time_s = 0.0;
    for (const Phase& p : phases) time_s += p.duration_s;
    return time_s;
}

}  // namespace

void drawSpeedProfile(AppState& state) {
    const Solution& solution = state.doc.solution();
    const TruckParams& truck = state.doc.scene().truck;
    const int r = findRoute(solution, state.ui.selected_route);
    if (r < 0 || !solution.routes[r].error.empty()) {
        ImGui::TextDisabled("Select a route to see its speed profile.");
        return;
    }
    const RouteResult& route = solution.routes[r];
    const ImU32 colour = colours::route(routeColourIndices(state.doc.scene(), solution)[r]);
    ImGui::Text("Speed profile: %s \xe2\x86\x92 %s", route.pair.c_str(), route.dump.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("  solid: turntable %.0f s   light: reversing %.0f s", route.turntable.time_s, route.reverse.time_s);

    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 size = ImGui::GetContentRegionAvail();
    if (size.x < 100.0f || size.y < 60.0f) return;
    ImGui::InvisibleButton("speed_plot", size);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float line_h = ImGui::GetTextLineHeight();
    const float strip_h = line_h + 3.0f;
    Plot plot;
    plot.lo = ImVec2(origin.x + 58.0f, origin.y + strip_h + 4.0f);
    plot.hi = ImVec2(origin.x + size.x - 12.0f, origin.y + size.y - 24.0f - strip_h - 4.0f);
    plot.time_max_s = std::max({totalTimeS(route.turntable.phases), totalTimeS(route.reverse.phases), 1.0});
    plot.speed_max_kmh = truck.max_forward_speed_kmh * 1.1;
    plot.speed_min_kmh = -truck.max_reverse_speed_kmh * 1.6;
    draw->AddRectFilled(plot.lo, plot.hi, IM_COL32(20, 22, 28, 255));

    // The turntable variant's phases in a strip above the plot, the reversing variant's below it.
    drawCurve(draw, plot, route.reverse.phases, (colour & 0x00FFFFFFu) | (120u << 24), plot.hi.y + 2.0f,
              plot.hi.y + 2.0f + strip_h);
    drawCurve(draw, plot, route.turntable.phases, colour, plot.lo.y - strip_h - 2.0f, plot.lo.y - 2.0f);
    draw->AddText(ImVec2(origin.x, plot.lo.y - strip_h - 2.0f), colours::kTextDim, "turnt.");
    draw->AddText(ImVec2(origin.x, plot.hi.y + 2.0f), colours::kTextDim, "revers.");

    const ImVec2 zero_a = plot.at(0.0, 0.0), zero_b = plot.at(plot.time_max_s, 0.0);
    draw->AddLine(zero_a, zero_b, IM_COL32(200, 200, 210, 120));
    char text[32];
    for (double kmh : {truck.max_forward_speed_kmh, 0.0, -truck.max_reverse_speed_kmh}) {
        std::snprintf(text, sizeof text, "%.1f", kmh);
        const ImVec2 p = plot.at(0.0, kmh);
        draw->AddText(ImVec2(plot.lo.x - ImGui::CalcTextSize(text).x - 6.0f, p.y - 0.5f * line_h), colours::kTextDim, text);
    }
    draw->AddText(ImVec2(origin.x, 0.5f * (plot.lo.y + plot.hi.y) - 0.5f * line_h), colours::kTextDim, "km/h");
    const double tick_s = niceLengthM(plot.time_max_s / 5.0);
    for (double t = 0.0; t <= plot.time_max_s + 1e-9; t += tick_s) {
        const ImVec2 p = plot.at(t, plot.speed_min_kmh);
        const float axis_y = plot.hi.y + strip_h + 4.0f;
        draw->AddLine(ImVec2(p.x, axis_y), ImVec2(p.x, axis_y + 4.0f), colours::kTextDim);
        std::snprintf(text, sizeof text, "%.0f s", t);
        draw->AddText(ImVec2(p.x - 0.5f * ImGui::CalcTextSize(text).x, axis_y + 5.0f), colours::kTextDim, text);
    }
    draw->AddRect(plot.lo, plot.hi, IM_COL32(70, 76, 90, 255));
}

}  // namespace haulpath::ui
