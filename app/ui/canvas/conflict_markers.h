#pragma once
// Where a route's body comes nearer a barrier than the margin, or leaves the
// boundary: on the canvas, the body drawn in red where the approach is closest
// and a ring on the obstacle, named with the clearance. A variant with no
// clear path has the first such place on its plain path marked, on the faint
// path drawn for it: what stopped it.
#include <imgui.h>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"
#include "canvas/variant_shown.h"
#include "canvas/view.h"

namespace haulpath::ui {

void drawConflicts(ImDrawList* draw, const View& view, const Scene& scene, const Solution& solution,
                   VariantShown shown);

// A truck that does not fit the turntable: the circle its corners sweep as the
// disc turns, in red around the disc, and a note.
void drawTurntableMisfit(ImDrawList* draw, const View& view, const DumpPoint& dump, const TurntableFit& fit);

// The conflict's wording, as the canvas and the inspector give it:
// "Crusher 0.42 m", "Crusher: overlaps", "leaves the boundary".
std::string conflictText(const Conflict& conflict);

}  // namespace haulpath::ui
