#pragma once
// Window state that is not part of the project: the view, what is selected,
// which variants are shown, gestures in progress. No UI state lives in statics.
#include <map>
#include <string>
#include <vector>

#include <imgui.h>

#include "envelope_drawing.h"
#include "file_browser.h"
#include "outline_drawing.h"
#include "haulpath/scene/sensitivity.h"
#include "handles.h"
#include "haulpath/geom/polygon.h"
#include "selection.h"
#include "view.h"

namespace haulpath::ui {

enum class VariantShown { Turntable, Reverse, Both };

// The "set scale" tool: two clicks on the image, then the distance.
struct ScaleTool {
    enum class Stage { Off, FirstPoint, SecondPoint, Distance };
    Stage stage = Stage::Off;
    Vec2 a_m, b_m;          // the clicks, in world metres under the old calibration
    double distance_m = 0.0;
    bool open_popup = false;
};

// The site's frame (calibration_tools.h): a click that says "this is (0, 0)",
// or two clicks along true north.
struct FrameTool {
    enum class Stage { Off, Origin, NorthFrom, NorthTo };
    Stage stage = Stage::Off;
    Vec2 from_m;
};

// The "+ Barrier" and "+ Boundary" tools: each click places a vertex, a
// double click or Enter closes the outline, Backspace takes back the last
// vertex, Esc drops it all.
struct OutlineTool {
    bool active = false;
    bool boundary = false;  // drawing the site's boundary rather than a barrier
    Polygon vertices;
};

// The measure tool (measure_tool.h): one end, then the other.
struct MeasureTool {
    bool active = false;
    bool has_a = false;
    bool has_b = false;  // a measurement finished (it shows until the next)
    Vec2 a_m, b_m;
    bool pressed = false;  // the button is down since the first end was placed
    ImVec2 press_px;
};

// A box dragged over empty canvas to select the points inside it.
struct BoxSelect {
    bool pressed = false;   // the left button went down on empty canvas
    bool dragging = false;  // and moved far enough to draw the box
    ImVec2 start_px;
};

// A selected barrier or boundary dragged by its inside, moved as a whole.
struct OutlineMove {
    bool active = false;
    Vec2 last_m;  // the cursor on the previous frame of the drag
};

struct WidgetRect {
    ImVec2 min;
    ImVec2 max;
};

// Records the last submitted widget's rectangle under `name` when enabled.
void recordWidget(struct UiState& ui, const std::string& name);

// The number field being typed into, and what it holds so far.
struct NumberEdit {
    ImGuiID id = 0;
    double value = 0.0;
};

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

// A typed value outside its range: shown under the field, not applied. Kept
// by the field's ImGui ID, not its label: the vertex rows of an outline each
// have an "x" and a "y", and the message belongs under the one typed into.
struct FieldError {
    ImGuiID field = 0;
    std::string message;
};

// The Sensitivity tab's figures and the scene they were worked out for.
struct SensitivityView {
    bool valid = false;
    Scene scene;
    std::vector<SensitivityGroup> groups;
};

// Route colours kept over a session: at most this many routes remembered.
constexpr std::size_t kMaxRouteColoursKept = 100000;

// File > Export > image: its size and what it shows.
struct ImageExport {
    int size_px[2] = {1600, 1000};
    bool whole_window = false;  // the whole window, or the canvas alone
    bool as_on_screen = false;  // the view's centre and zoom, or the site fitted
};

struct UiState {
    View view;
    bool view_fitted = false;  // false: fit the site on the next frame
    bool view_moved = false;   // panned or zoomed since the site was fitted
    VariantShown variant = VariantShown::Both;
    RouteKey selected_route;
    Selection selection;
    // The others selected with `selection` (multi_select.h), valid while
    // `selection` is still `group_leader`.
    std::vector<Selection> group;
    Selection group_leader;
    HandleDrag drag;
    FieldError field_error;
    NumberEdit number_edit;
    // The name field edits a copy, applied when the user leaves the field.
    std::string name_buffer;
    bool show_grid = true;
    bool show_arrows = true;
    bool show_route_numbers = false;  // route_numbers.h: shown anyway when colours repeat
    FileBrowser browser;
    ScaleTool scale_tool;
    FrameTool frame_tool;
    OutlineTool outline_tool;
    MeasureTool measure;
    BoxSelect box_select;
    OutlineMove outline_move;
    bool show_envelope = false;  // the bodies' swept envelopes around the paths
    bool show_plain = false;     // beside each planned path, the path with no barriers
    ViaDrag via_drag;
    EnvelopeCache envelopes;
    // The colour each route (pair, dump) was given: see routeColourIndices.
    std::map<std::pair<std::string, std::string>, int> route_colours;
    OutlineFills outline_fills;
    std::string status;        // one line at the foot of the canvas
    std::vector<WidgetRect> labels_placed;  // the points' names drawn this frame, to stack the next
    bool tooltip_held = false;  // a button was let go here: no path tooltip until the cursor moves on
    ImVec2 tooltip_held_at;
    bool recovery_offered = false;  // a recovery copy awaits the user's answer
    SensitivityView sensitivity;
    // What the last "Reduce crossings" did, shown in its window until closed.
    std::string reduction_report;
    bool show_reduction = false;
    ImageExport image_export;
    bool show_controls = false;  // Help > Controls
    bool show_about = false;     // Help > About
    // Screen rectangles of named widgets, recorded only when asked: scripted
    // input (tests, the off-screen shell) finds the fields it types into.
    bool record_widgets = false;
    std::map<std::string, WidgetRect> widget_rects;
};

}  // namespace haulpath::ui
