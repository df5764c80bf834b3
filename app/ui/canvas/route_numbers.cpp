#include "canvas/route_numbers.h"

#include <algorithm>
#include <cstdio>

#include "canvas/screen_cells.h"
#include "haulpath/report/route_tags.h"
#include "widgets/colours.h"

namespace haulpath::ui {

namespace {

// Text on a palette colour: dark reads on every one of them.
constexpr ImU32 kNumberText = IM_COL32(16, 18, 24, 255);
// About a three-digit disc across.
constexpr float kNumberCellPx = 24.0f;

}  // namespace

bool routeNumbersShown(bool asked, const std::vector<int>& colour_of_route) {
    return asked || route_colours_repeat(colour_of_route);
}

float routeNumberRadiusPx(int number) {
    char text[16];
    std::snprintf(text, sizeof text, "%d", number);
    const ImVec2 size = ImGui::CalcTextSize(text);
    return 0.5f * std::max(size.x, size.y) + 2.0f;
}

void drawRouteNumber(ImDrawList* draw, ImVec2 centre, ImU32 colour, int number) {
    char text[16];
    std::snprintf(text, sizeof text, "%d", number);
    const ImVec2 size = ImGui::CalcTextSize(text);
    const float r = routeNumberRadiusPx(number);
    draw->AddCircleFilled(centre, r + 1.5f, colours::kHalo);
    draw->AddCircleFilled(centre, r, colour);
    draw->AddText(ImVec2(centre.x - 0.5f * size.x, centre.y - 0.5f * size.y), kNumberText, text);
}

void drawRouteNumbers(ImDrawList* draw, const View& view, const Solution& solution,
                      const std::vector<int>& colour_of_route, VariantShown shown, int selected_route) {
    // A disc whose cell is taken would cover one drawn already: the selected
    // route's go first, so that it always has its own.
    ScreenCells cells(view.visible(20.0), kNumberCellPx);
    const auto draw_route = [&](std::size_t r) {
        const RouteResult& route = solution.routes[r];
        const int number = static_cast<int>(r) + 1;
        const ImU32 colour = colours::route(colour_of_route[r]);
        for (const VariantResult* variant : {shown != VariantShown::Reverse ? &route.turntable : nullptr,
                                             shown != VariantShown::Turntable ? &route.reverse : nullptr}) {
            if (!variant) continue;
            const std::optional<Pose> at = route_tag_pose(*variant);
            if (!at) continue;
            const ImVec2 p = view.worldToScreen(at->position());
            if (cells.take(p) || static_cast<int>(r) == selected_route) drawRouteNumber(draw, p, colour, number);
        }
    };
    if (selected_route >= 0 && static_cast<std::size_t>(selected_route) < solution.routes.size())
        draw_route(static_cast<std::size_t>(selected_route));
    for (std::size_t r = 0; r < solution.routes.size(); ++r)
        if (static_cast<int>(r) != selected_route) draw_route(r);
}

}  // namespace haulpath::ui
