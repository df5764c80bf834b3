#pragma once
// The swept envelopes on the canvas ("Show: envelope"): the region each
// route's body covers, a translucent band in the route's colour edged by its
// outline. Worked out again only when the scene changes.
#include <cstdint>
#include <vector>

#include <imgui.h>

#include "haulpath/geom/trapezoids.h"
#include "haulpath/scene/envelopes.h"

namespace haulpath::ui {

struct AppState;

// The envelopes of one solution, with their fills as convex pieces.
struct EnvelopeCache {
    std::uint64_t revision = ~std::uint64_t{0};  // the document's, when they were made
    std::vector<RouteEnvelopes> routes;
    std::vector<std::vector<Trapezoid>> turntable_fill;  // per route
    std::vector<std::vector<Trapezoid>> reverse_fill;
};

void drawEnvelopes(AppState& state, ImDrawList* draw, const std::vector<int>& colour_of_route);

}  // namespace haulpath::ui
