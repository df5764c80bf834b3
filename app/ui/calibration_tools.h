#pragma once
// Setting the image's scale: the "set scale" tool (click two points on the
// image, type the distance between them), and the image's world file when
// one comes with it (read by core's read_world_file). And the site's frame:
// "this is (0, 0)" (one click) and true north (two clicks along it).
//
// The scale keeps the layout's coordinates and scales the image under them:
// the layout was drawn in metres. The origin and north keep the layout where
// it is on the image: the origin moves every coordinate with it (move_origin),
// and north turns nothing, as the grid stays the grid (Site::north_deg).
#include <string>

#include "app_state.h"

namespace haulpath::ui {

// Sets the image and, when a world file comes with it, its calibration.
void setSiteImage(AppState& state, const std::string& stored_path, const std::string& resolved_path);

// Starts the two-click tool.
void beginSetScale(AppState& state);
// Takes a canvas click while the tool runs; returns true when it used it.
bool setScaleClick(AppState& state, Vec2 world_m);
// Draws the tool's points and its distance dialog.
void drawSetScale(AppState& state, ImDrawList* draw);

void beginSetOrigin(AppState& state);
void beginSetNorth(AppState& state);
// Takes a canvas click while either runs; returns true when it used it.
bool frameToolClick(AppState& state, Vec2 world_m);
// The line to the cursor while north is being shown, with its bearing.
void drawFrameTool(AppState& state, ImDrawList* draw);
// The grid bearing of true north from a line along it, in (-180, 180].
double northFromLineDeg(Vec2 from_m, Vec2 to_m);

}  // namespace haulpath::ui
