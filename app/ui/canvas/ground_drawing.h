#pragma once
// The ground each variant needs about each dump on the canvas ("Show:
// ground"): hatched in the variant's colour, edged, with the circle it is
// measured within. The ground itself is the decision's (document/derived.h).
#include <imgui.h>

#include "canvas/variant_shown.h"
#include "canvas/view.h"
#include "document/derived.h"

namespace haulpath::ui {

// The turntable's ground in blue, reversing's in orange, for the variants shown.
void drawGround(ImDrawList* draw, const View& view, const GroundSet& ground, VariantShown shown, ImTextureID hatch);

ImU32 groundColour(bool turntable, int alpha = 255);

}  // namespace haulpath::ui
