#pragma once
// Drawing the site's outlines on the canvas: each barrier filled, hatched and
// edged in its kind's colour with its name, the boundary as a bold dashed edge
// with the ground outside it shaded. Everything is clipped to the viewport in
// double precision first, so an outline of any size at any zoom draws a
// bounded number of vertices.
#include <imgui.h>

#include <cstdint>
#include <vector>

#include "haulpath/geom/trapezoids.h"
#include "haulpath/scene/scene.h"
#include "document/selection.h"
#include "widgets/texture.h"
#include "canvas/view.h"

namespace haulpath::ui {

// The selected outline, and the barriers selected with it (`group`), are
// drawn as selected.
// `fills`: each barrier as convex pieces (document/derived.h); `hatch`: the
// pattern they are hatched with, made once when the shell can make textures
// (without, the hatch is drawn as lines).
void drawOutlines(ImDrawList* draw, const View& view, const Scene& scene, const Selection& selection,
                  const std::vector<Selection>& group, const std::vector<std::vector<Trapezoid>>& fills,
                  MadeTexture& hatch, const TextureUploader& textures);


// Convex pieces that abut, filled and hatched in `colour` with the pattern
// `hatch` (the texture drawOutlines made), cut to the viewport; without the
// pattern, filled plain in `plain` (as in the tests).
void fillHatched(ImDrawList* draw, const View& view, const std::vector<Trapezoid>& pieces, ImTextureID hatch,
                 ImU32 colour, ImU32 plain);

// An outline being drawn by the "+ Barrier" or "+ Boundary" tool, with the
// rubber band from its last vertex to the cursor.
void drawOutlineInProgress(ImDrawList* draw, const View& view, const Polygon& vertices, Vec2 cursor_m, bool boundary);

// The outline's fill colour for a barrier kind (legend and inspector too).
ImU32 barrierColour(BarrierKind kind, int alpha = 255);

// A line between two world points, clipped to the viewport in double
// precision first, so an end far off at a close zoom draws what shows.
void strokeWorldSegment(ImDrawList* draw, const View& view, Vec2 a_m, Vec2 b_m, ImU32 colour, float px);

}  // namespace haulpath::ui
