#pragma once
// Setting the image's scale: the "set scale" tool (click two points on the
// image, type the distance between them) and ESRI world files (.pgw, .jgw,
// .wld beside the image), which GIS exports provide.
#include <optional>
#include <string>

#include "app_state.h"

namespace haulpath::ui {

// The world file beside `image_path`, if any, as a calibration. Rotated world
// files (non-zero rotation terms) are rejected with `error` set.
std::optional<Calibration> readWorldFile(const std::string& image_path, std::string& error);

// Sets the image and, when a world file comes with it, its calibration.
void setSiteImage(AppState& state, const std::string& stored_path, const std::string& resolved_path);

// Starts the two-click tool.
void beginSetScale(AppState& state);
// Takes a canvas click while the tool runs; returns true when it used it.
bool setScaleClick(AppState& state, Vec2 world_m);
// Draws the tool's points and its distance dialog.
void drawSetScale(AppState& state, ImDrawList* draw);

}  // namespace haulpath::ui
