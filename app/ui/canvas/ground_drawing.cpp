#include "canvas/ground_drawing.h"

#include <cmath>

#include "canvas/outline_drawing.h"

namespace haulpath::ui {

namespace {

// A circle of so many chords: within a pixel of true up to 2,000 px across.
constexpr int kCircleChords = 160;

void drawVariant(ImDrawList* draw, const View& view, const VariantGround& ground, const std::vector<Trapezoid>& fill,
                 bool turntable, ImTextureID hatch) {
    fillHatched(draw, view, fill, hatch, groundColour(turntable, 150), groundColour(turntable, 60));
    for (const Polygon& outline : ground.outlines)
        for (std::size_t i = 0; i < outline.size(); ++i)
            strokeWorldSegment(draw, view, outline[i], outline[(i + 1) % outline.size()], groundColour(turntable, 220), 1.5f);
}

}  // namespace

ImU32 groundColour(bool turntable, int alpha) {
    return turntable ? IM_COL32(70, 150, 255, alpha) : IM_COL32(255, 150, 60, alpha);
}

void drawGround(ImDrawList* draw, const View& view, const GroundSet& set, VariantShown shown, ImTextureID hatch) {
    for (std::size_t d = 0; d < set.ground.dumps.size(); ++d) {
        const DumpGround& dump = set.ground.dumps[d];
        if (!dump.measured()) continue;
        // Reversing's under the turntable's: the turntable's is most often within it.
        if (showsReverse(shown)) drawVariant(draw, view, dump.reverse, set.reverse_fill[d], false, hatch);
        if (showsTurntable(shown)) drawVariant(draw, view, dump.turntable, set.turntable_fill[d], true, hatch);
        const Vec2 c = dump.within.centre;
        const double r_m = dump.within.radius_m;
        for (int k = 0; k < kCircleChords; ++k) {
            const double a0 = 2.0 * kPi * k / kCircleChords, a1 = 2.0 * kPi * (k + 1) / kCircleChords;
            // Dashed: every other chord.
            if (k % 2) continue;
            strokeWorldSegment(draw, view, c + Vec2{r_m * std::cos(a0), r_m * std::sin(a0)},
                               c + Vec2{r_m * std::cos(a1), r_m * std::sin(a1)}, IM_COL32(255, 255, 255, 110), 1.0f);
        }
    }
}

}  // namespace haulpath::ui
