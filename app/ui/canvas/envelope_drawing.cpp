#include "canvas/envelope_drawing.h"

#include <algorithm>

#include "widgets/colours.h"

namespace haulpath::ui {

namespace {

constexpr int kFillAlpha = 46;
constexpr int kEdgeAlpha = 170;

// Whether the world box of `points` can show in the viewport.
template <class Points>
bool visible(const View& view, const ScreenBox& r, const Points& points) {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const Vec2& p : points) {
        const ScreenPoint s = view.worldToScreenExact(p);
        x0 = std::min(x0, s.x_px);
        y0 = std::min(y0, s.y_px);
        x1 = std::max(x1, s.x_px);
        y1 = std::max(y1, s.y_px);
    }
    return x0 <= r.x1_px && x1 >= r.x0_px && y0 <= r.y1_px && y1 >= r.y0_px;
}

void drawOne(ImDrawList* draw, const View& view, const Envelope& envelope, const std::vector<Trapezoid>& fill,
             ImU32 fill_colour, ImU32 edge_colour) {
    const ScreenBox r = view.visible(2.0);
    // The pieces abut: without feathering their shared edges leave no seams.
    const ImDrawListFlags flags = draw->Flags;
    draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    for (const Trapezoid& t : fill) {
        const std::array<Vec2, 4> corners = t.corners();
        if (!visible(view, r, corners)) continue;
        ImVec2 screen[4];
        for (int i = 0; i < 4; ++i) screen[i] = view.worldToScreen(corners[i]);
        draw->AddConvexPolyFilled(screen, 4, fill_colour);
    }
    draw->Flags = flags;
    for (const Polygon& outline : envelope.outlines) {
        for (std::size_t i = 0; i < outline.size(); ++i) {
            const std::array<Vec2, 2> edge{outline[i], outline[(i + 1) % outline.size()]};
            if (!visible(view, r, edge)) continue;
            draw->AddLine(view.worldToScreen(edge[0]), view.worldToScreen(edge[1]), edge_colour, 1.0f);
        }
    }
}

}  // namespace

void drawEnvelopes(ImDrawList* draw, const View& view, const EnvelopeSet& envelopes, VariantShown shown,
                   const std::vector<int>& colour_of_route) {
    for (std::size_t r = 0; r < envelopes.routes.size() && r < colour_of_route.size(); ++r) {
        const ImU32 fill = colours::route(colour_of_route[r], kFillAlpha);
        const ImU32 edge = colours::route(colour_of_route[r], kEdgeAlpha);
        if (showsTurntable(shown)) drawOne(draw, view, envelopes.routes[r].turntable, envelopes.turntable_fill[r], fill, edge);
        if (showsReverse(shown)) drawOne(draw, view, envelopes.routes[r].reverse, envelopes.reverse_fill[r], fill, edge);
    }
}

}  // namespace haulpath::ui
