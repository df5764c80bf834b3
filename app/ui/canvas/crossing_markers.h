#pragma once
// Where the routes shown cross: on the canvas, a ring at each crossing with
// its angle beside it, red when below the rule and amber otherwise; a shared
// stretch drawn as a broad red band along it. With both variants shown, each
// label says which.
#include <imgui.h>

#include <cstddef>
#include <vector>

#include "haulpath/scene/solution.h"
#include "canvas/variant_shown.h"
#include "canvas/view.h"
#include "widgets/widget_state.h"

namespace haulpath::ui {

// A variant with more marks than this (crossings and shared stretches) has
// only the selected route's drawn: past it they hide the paths, and no one
// reads them one by one (the results list them all).
constexpr std::size_t kMarksDrawnAll = 2000;

// `selected_route`: an index into the solution's routes, or -1. `names`: the
// points' names placed on the canvas this frame, which a crossing's angle is
// not written over. True when a variant was crowded, so that only the
// selected route's marks were drawn.
bool drawCrossings(ImDrawList* draw, const View& view, const Solution& solution, VariantShown shown,
                   int selected_route = -1, const std::vector<WidgetRect>& names = {});

// Says, at the canvas's foot above the scale bar, that the crossings are
// marked for the selected route alone.
void drawCrowdedNote(ImDrawList* draw, const View& view);

}  // namespace haulpath::ui
