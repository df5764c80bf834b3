#pragma once
// What the canvas and its tools share between frames: the view, what is
// selected, which variants show, the gesture of the handle held, and the
// status line. Each tool keeps its own state beside it (canvas/tools/), and
// the window's panels theirs (state/ui_state.h).
#include <string>
#include <vector>

#include <imgui.h>

#include "canvas/handles.h"
#include "canvas/variant_shown.h"
#include "canvas/view.h"
#include "document/route_colours.h"
#include "document/selection.h"
#include "widgets/widget_state.h"

namespace haulpath::ui {

struct CanvasState : WidgetState {
    View view;
    bool view_fitted = false;  // false: fit the site on the next frame
    bool view_moved = false;   // panned or zoomed since the site was fitted
    VariantShown variant = VariantShown::Both;
    RouteKey selected_route;
    Selection selection;
    // The others selected with `selection` (canvas/tools/multi_select.h),
    // valid while `selection` is still `group_leader`.
    std::vector<Selection> group;
    Selection group_leader;
    HandleDrag drag;
    bool show_grid = true;
    bool show_arrows = true;
    bool show_route_numbers = false;  // canvas/route_numbers.h: shown anyway when colours repeat
    bool show_envelope = false;       // the bodies' swept envelopes around the paths
    bool show_ground = false;         // the ground each variant needs about each dump
    bool show_plain = false;          // beside each planned path, the path with no barriers
    RouteColours route_colours;       // see routeColourIndices
    std::string status;               // one line at the foot of the canvas
    std::vector<WidgetRect> labels_placed;  // the points' names drawn this frame, to stack the next
    bool tooltip_held = false;  // a button was let go here: no path tooltip until the cursor moves on
    ImVec2 tooltip_held_at;
};

}  // namespace haulpath::ui
