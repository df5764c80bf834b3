#pragma once
// Where the routes shown cross: on the canvas, a ring at each crossing with
// its angle beside it, red when below the rule and amber otherwise; a shared
// stretch drawn as a broad red band along it. With both variants shown, each
// label says which.
#include <imgui.h>

#include <vector>

#include "haulpath/scene/solution.h"
#include "canvas/variant_shown.h"
#include "canvas/view.h"
#include "widgets/widget_state.h"

namespace haulpath::ui {

// `names`: the points' names placed on the canvas this frame, which a
// crossing's angle is not written over.
void drawCrossings(ImDrawList* draw, const View& view, const Solution& solution, VariantShown shown,
                   const std::vector<WidgetRect>& names = {});

}  // namespace haulpath::ui
