#pragma once
// Setting the image's scale: the "set scale" tool (click two points on the
// image, type the distance between them), and the image's world file when
// one comes with it (read by core's read_world_file).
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

}  // namespace haulpath::ui
