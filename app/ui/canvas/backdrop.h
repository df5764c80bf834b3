#pragma once
// What the canvas draws under and over the paths: the site image or a metric
// grid, the scale bar, the north arrow and the legend.
#include <imgui.h>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"
#include "canvas/site_image.h"
#include "canvas/variant_shown.h"
#include "canvas/view.h"

namespace haulpath::ui {

void drawSiteImage(ImDrawList* draw, const View& view, const SiteImage& image, const Calibration& calibration);
// The grid's lines and their coordinates, in the site's grid (the scene's
// positions are less `origin_m`).
void drawGrid(ImDrawList* draw, const View& view, Vec2 origin_m);
// The spacing of the finest grid lines drawn at this zoom.
double gridStepM(const View& view);
void drawScaleBar(ImDrawList* draw, const View& view);
// The arrow points to true north (Site::north_deg); when that is not up, a
// thin line marks the grid's north (GN).
void drawNorthArrow(ImDrawList* draw, const View& view, double north_deg);
// The routes' colours (with their numbers when `numbers`), the line styles
// of the variants shown and, when the variants shown have crossings, their
// rings.
void drawLegend(ImDrawList* draw, const View& view, const Solution& solution, const std::vector<int>& colour_of_route,
                VariantShown shown, bool numbers);

// Text with a dark halo, readable on any image.
void drawLabel(ImDrawList* draw, ImVec2 at_px, ImU32 colour, const char* text);

}  // namespace haulpath::ui
