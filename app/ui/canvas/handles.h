#pragma once
// A directed-point handle: a position knob and, at the end of an arm along the
// heading, a bearing knob. Dragging the first moves the point, dragging the
// second turns it (Shift snaps the bearing to 15 degrees; Ctrl snaps the
// position onto another point within a few pixels, or else onto the grid).
#include <imgui.h>

#include <vector>

#include "haulpath/geom/geometry.h"
#include "canvas/view.h"

namespace haulpath::ui {

constexpr double kBearingSnapDeg = 15.0;

enum class HandleShape { Circle, Square, Diamond };

struct HandleStyle {
    ImU32 fill = IM_COL32(255, 255, 255, 255);
    HandleShape shape = HandleShape::Circle;
    float radius_px = 7.0f;
    float arm_px = 36.0f;
    bool selected = false;
    bool hollow = false;  // e.g. an unpinned reverse point
};

// Within this of a point, Ctrl puts a dragged point on it.
constexpr float kSnapPx = 10.0f;

// Per-gesture state that must outlive a frame; one drag happens at a time.
struct HandleDrag {
    Vec2 grab_offset_m;  // point minus cursor, so the point does not jump to the cursor
    // What Ctrl snaps to, set by the canvas each frame: the scene's points and
    // the grid's step as drawn.
    std::vector<Vec2> snap_points_m;
    double grid_step_m = 0.0;
    // Knobs stacked under the cursor: a click where the last one was takes
    // the next of them (beginKnobCycle), so every one can be picked.
    ImVec2 last_click_px{-1e9f, -1e9f};
    int skip = 0;             // knobs under the cursor passed over this frame
    int under_cursor = 0;     // counted while this frame's knobs are submitted
    int under_cursor_last = 0;
};

// Call before the frame's handles and after them: a click on the spot of the
// last click moves on to the next knob stacked there.
void beginKnobCycle(HandleDrag& drag);
void endKnobCycle(HandleDrag& drag);

// `target_m` snapped as a Ctrl-drag of the point now at `own_m` snaps it: onto
// the nearest other point within kSnapPx, or else onto the grid.
Vec2 snappedPosition(Vec2 target_m, Vec2 own_m, const View& view, const HandleDrag& drag);

struct HandleEvents {
    bool changed = false;    // the pose moved this frame
    bool activated = false;  // a knob was pressed this frame
    bool active = false;     // a knob is held
    bool turning = false;    // the bearing knob is held
    bool hovered = false;
};

// Submits two InvisibleButtons; submit handles before the canvas background so
// they win the hover.
HandleEvents directedPointHandle(const char* id, Pose& pose, const View& view, const HandleStyle& style,
                                 HandleDrag& drag);

// Bearing in degrees rounded to the nearest multiple of `step_deg`, as a heading.
double snappedHeadingRad(double heading_rad, double step_deg);

}  // namespace haulpath::ui
