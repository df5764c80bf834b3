#pragma once
// Route numbers on the canvas (haulpath/report/route_tags.h): shown when two
// routes share a colour, or when the user asks for them (View > Route
// numbers); each drawn variant carries its route's number half way along
// its inbound leg, and the legend and the results show it beside the name.
#include <imgui.h>

#include <vector>

#include "haulpath/scene/solution.h"
#include "canvas/variant_shown.h"
#include "canvas/view.h"

namespace haulpath::ui {

bool routeNumbersShown(bool asked, const std::vector<int>& colour_of_route);

// A number in a disc of the route's colour, centred on `centre`, with a
// dark halo so that it reads over any path or image.
void drawRouteNumber(ImDrawList* draw, ImVec2 centre, ImU32 colour, int number);
// The disc's radius for `number`, so that rows can make room for it.
float routeNumberRadiusPx(int number);

// Every route's number on each of its variants shown that is on screen,
// but for those that would cover one drawn before them; the selected route's
// (an index into the solution's routes, or -1) are drawn first, and always.
void drawRouteNumbers(ImDrawList* draw, const View& view, const Solution& solution,
                      const std::vector<int>& colour_of_route, VariantShown shown, int selected_route = -1);

}  // namespace haulpath::ui
