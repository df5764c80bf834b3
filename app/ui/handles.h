#pragma once
// A directed-point handle: a position knob and, at the end of an arm along the
// heading, a bearing knob. Dragging the first moves the point, dragging the
// second turns it (Shift snaps the bearing to 15 degrees).
#include <imgui.h>

#include "haulpath/geom/geometry.h"
#include "view.h"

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

// Per-gesture state that must outlive a frame; one drag happens at a time.
struct HandleDrag {
    Vec2 grab_offset_m;  // point minus cursor, so the point does not jump to the cursor
};

struct HandleEvents {
    bool changed = false;    // the pose moved this frame
    bool activated = false;  // a knob was pressed this frame
    bool active = false;     // a knob is held
    bool hovered = false;
};

// Submits two InvisibleButtons; submit handles before the canvas background so
// they win the hover.
HandleEvents directedPointHandle(const char* id, Pose& pose, const View& view, const HandleStyle& style,
                                 HandleDrag& drag);

// Bearing in degrees rounded to the nearest multiple of `step_deg`, as a heading.
double snappedHeadingRad(double heading_rad, double step_deg);

}  // namespace haulpath::ui
