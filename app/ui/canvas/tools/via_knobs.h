#pragma once
// The planner's own via-points, drawn as small hollow knobs on the planned
// paths; dragging one makes it a user waypoint (one undo step with the drag).
#include "canvas/canvas_state.h"
#include "document/document.h"

namespace haulpath::ui {

// A planner's via-point being dragged: on its first move it becomes a user
// waypoint (inserted where the via-point lies in the route), which the rest
// of the drag moves; the knob keeps its identity while the route re-plans.
struct ViaDrag {
    bool active = false;
    int slot = -1;          // the knob's identity in this gesture
    RouteKey route;
    WaypointList list = WaypointList::Outbound;
    int insert_at = 0;      // where in the list the waypoint goes
    int waypoint = -1;      // its index once inserted
    Pose pose;
};

// Submit with the other handles, before the canvas background.
void drawViaKnobs(Document& doc, CanvasState& ui, ViaDrag& drag, bool interactive);

}  // namespace haulpath::ui
