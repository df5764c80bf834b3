#pragma once
// Setting the image's scale: the "set scale" tool (click two points on the
// image, type the distance between them), and the image's world file when
// one comes with it (read by core's read_world_file). And the site's frame:
// "this point is at E, N" (one click, then its grid coordinates typed) and
// true north (two clicks along it).
//
// The scale keeps the layout's coordinates and scales the image under them:
// the layout was drawn in metres. The origin and north keep the layout where
// it is on the image: the point's grid coordinates shift every coordinate
// with it (place_in_grid),
// and north turns nothing, as the grid stays the grid (Site::north_deg).
#include <string>

#include <imgui.h>

#include "canvas/canvas_state.h"
#include "document/document.h"

namespace haulpath::ui {

// The "set scale" tool: two clicks on the image, then the distance.
struct ScaleTool {
    enum class Stage { Off, FirstPoint, SecondPoint, Distance };
    Stage stage = Stage::Off;
    Vec2 a_m, b_m;          // the clicks, in world metres under the old calibration
    std::string distance_text;  // as typed, read by widgets/typed_number.h
    bool open_popup = false;
};

// The site's frame: a click and the grid coordinates of the point clicked
// (offered as they are, so (0, 0) makes it the origin), or two clicks along
// true north.
struct FrameTool {
    enum class Stage { Off, Origin, Coordinates, NorthFrom, NorthTo };
    Stage stage = Stage::Off;
    Vec2 from_m;                          // the point clicked, as the scene holds it
    std::string east_text, north_text;    // as typed, read by widgets/typed_number.h
    bool open_popup = false;
};

// Sets the image and, when a world file comes with it, its calibration.
void setSiteImage(Document& doc, CanvasState& ui, const std::string& stored_path, const std::string& resolved_path);

// Starts the two-click tool.
void beginSetScale(CanvasState& ui, ScaleTool& tool);
// Takes a canvas click while the tool runs; returns true when it used it.
bool setScaleClick(CanvasState& ui, ScaleTool& tool, Vec2 world_m);
// Draws the tool's points and its distance dialog.
void drawSetScale(ImDrawList* draw, Document& doc, CanvasState& ui, ScaleTool& tool);

void beginSetOrigin(CanvasState& ui, FrameTool& tool);
void beginSetNorth(CanvasState& ui, FrameTool& tool);
// Takes a canvas click while either runs; returns true when it used it.
bool frameToolClick(Document& doc, CanvasState& ui, FrameTool& tool, Vec2 world_m);
// The line to the cursor while north is being shown, with its bearing; the
// dialog for the grid coordinates of the point clicked.
void drawFrameTool(ImDrawList* draw, Document& doc, CanvasState& ui, FrameTool& tool);
// The grid bearing of true north from a line along it, in (-180, 180].
double northFromLineDeg(Vec2 from_m, Vec2 to_m);

}  // namespace haulpath::ui
