#include "canvas/outline_drawing.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "canvas/backdrop.h"
#include "widgets/colours.h"
#include "haulpath/scene/outline_edits.h"

namespace haulpath::ui {

namespace {

constexpr int kHatchSpacingPx = 9;
constexpr float kEdgePx = 2.0f;
constexpr float kBoundaryPx = 3.0f;
constexpr double kBoundaryDashPx = 14.0;
// Hatching is the one part whose cost grows with an outline's size on screen
// times its vertices; past this many edge tests in a frame the rest go unhatched.
constexpr long kHatchBudget = 4000000;

// The viewport in screen pixels (double), grown by a margin for line caps.

std::vector<ScreenPoint> toScreen(const View& view, const Polygon& outline) {
    std::vector<ScreenPoint> points;
    points.reserve(outline.size());
    for (const Vec2& v : outline) points.push_back(view.worldToScreenExact(v));
    return points;
}

ScreenBox boundsOf(const std::vector<ScreenPoint>& points) {
    ScreenBox b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const ScreenPoint& p : points) {
        b.x0_px = std::min(b.x0_px, p.x_px);
        b.y0_px = std::min(b.y0_px, p.y_px);
        b.x1_px = std::max(b.x1_px, p.x_px);
        b.y1_px = std::max(b.y1_px, p.y_px);
    }
    return b;
}

bool overlaps(const ScreenBox& a, const ScreenBox& b) { return a.x0_px <= b.x1_px && b.x0_px <= a.x1_px && a.y0_px <= b.y1_px && b.y0_px <= a.y1_px; }

// The part [t0, t1] of a -> b inside `box` (Liang-Barsky); false when none is.
bool clip(ScreenPoint a, ScreenPoint b, const ScreenBox& box, double& t0, double& t1) {
    t0 = 0.0;
    t1 = 1.0;
    const double dx = b.x_px - a.x_px, dy = b.y_px - a.y_px;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x_px - box.x0_px, box.x1_px - a.x_px, a.y_px - box.y0_px, box.y1_px - a.y_px};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0) return false;
            continue;
        }
        const double r = q[i] / p[i];
        if (p[i] < 0.0) {
            t0 = std::max(t0, r);
        } else {
            t1 = std::min(t1, r);
        }
        if (t0 > t1) return false;
    }
    return true;
}

ImVec2 lerp(ScreenPoint a, ScreenPoint b, double t) {
    return ImVec2(static_cast<float>(a.x_px + t * (b.x_px - a.x_px)), static_cast<float>(a.y_px + t * (b.y_px - a.y_px)));
}

void strokeEdge(ImDrawList* draw, ScreenPoint a, ScreenPoint b, const ScreenBox& box, ImU32 colour, float px) {
    double t0, t1;
    if (clip(a, b, box, t0, t1)) draw->AddLine(lerp(a, b, t0), lerp(a, b, t1), colour, px);
}

// Dashes along an edge, their phase counted in pixels from the outline's first
// vertex so they stay in place as the view moves.
void dashEdge(ImDrawList* draw, ScreenPoint a, ScreenPoint b, double start_px, const ScreenBox& box, ImU32 colour,
              float px) {
    double t0, t1;
    const double length_px = std::hypot(b.x_px - a.x_px, b.y_px - a.y_px);
    if (length_px <= 0.0 || !clip(a, b, box, t0, t1)) return;
    const double period_px = 2.0 * kBoundaryDashPx;
    double s = t0 * length_px;
    const double end = t1 * length_px;
    s = std::floor((start_px + s) / period_px) * period_px - start_px;
    for (; s < end; s += period_px) {
        const double d0 = std::max(s, t0 * length_px), d1 = std::min(s + kBoundaryDashPx, end);
        if (d1 > d0) draw->AddLine(lerp(a, b, d0 / length_px), lerp(a, b, d1 / length_px), colour, px);
    }
}

// Hatches the outline with 45-degree lines kHatchSpacingPx apart: each line's
// crossings with the edges, in order, pair up into the stretches inside, so a
// concave outline hatches right.
void hatch(ImDrawList* draw, const std::vector<ScreenPoint>& points, const ScreenBox& bounds, const ScreenBox& view_box,
           ImU32 colour, long& budget) {
    // Lines x - y = c, for c over what both boxes cover.
    const ScreenBox b{std::max(bounds.x0_px, view_box.x0_px), std::max(bounds.y0_px, view_box.y0_px), std::min(bounds.x1_px, view_box.x1_px),
                      std::min(bounds.y1_px, view_box.y1_px)};
    if (b.x0_px > b.x1_px || b.y0_px > b.y1_px) return;
    const double c0 = std::ceil((b.x0_px - b.y1_px) / kHatchSpacingPx) * kHatchSpacingPx, c1 = b.x1_px - b.y0_px;
    const std::size_t n = points.size();
    std::vector<double> crossings;
    for (double c = c0; c <= c1; c += kHatchSpacingPx) {
        budget -= static_cast<long>(n);
        if (budget < 0) return;
        crossings.clear();
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const double fa = points[j].x_px - points[j].y_px - c, fb = points[i].x_px - points[i].y_px - c;
            if ((fa > 0.0) == (fb > 0.0)) continue;
            const double t = fa / (fa - fb);
            crossings.push_back(points[j].y_px + t * (points[i].y_px - points[j].y_px));  // y along the line
        }
        std::sort(crossings.begin(), crossings.end());
        for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
            const ScreenPoint a{c + crossings[k], crossings[k]}, e{c + crossings[k + 1], crossings[k + 1]};
            strokeEdge(draw, a, e, view_box, colour, 1.0f);
        }
    }
}

// Inside the outline: its vertices' mean when that is inside (most shapes),
// else the middle of its longest edge (a berm bending round a pad).
ImVec2 labelPlace(const Polygon& outline, const View& view) {
    Vec2 mean{0.0, 0.0};
    for (const Vec2& v : outline) mean = mean + v;
    mean = {mean.x_m / outline.size(), mean.y_m / outline.size()};
    if (!point_in_polygon(mean, outline)) {
        double longest_m = -1.0;
        for (std::size_t i = 0; i < outline.size(); ++i) {
            const Vec2 a = outline[i], b = outline[(i + 1) % outline.size()];
            if (norm(b - a) > longest_m) {
                longest_m = norm(b - a);
                mean = {0.5 * (a.x_m + b.x_m), 0.5 * (a.y_m + b.y_m)};
            }
        }
    }
    return view.worldToScreen(mean);
}

// The convex polygon `in` cut to `box` (Sutherland-Hodgman), in double
// precision. Each cut point is worked from its edge's ends taken in one order,
// so two pieces sharing an edge are cut at the same point and leave no seam.
std::vector<ScreenPoint> clipConvex(const std::vector<ScreenPoint>& in, const ScreenBox& box) {
    std::vector<ScreenPoint> points = in, out;
    const auto cut = [&](auto inside, auto meet) {
        out.clear();
        for (std::size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
            const ScreenPoint a = points[j], b = points[i];
            const bool in_a = inside(a), in_b = inside(b);
            if (in_a != in_b) {
                const bool ordered = a.x_px < b.x_px || (a.x_px == b.x_px && a.y_px < b.y_px);
                out.push_back(ordered ? meet(a, b) : meet(b, a));
            }
            if (in_b) out.push_back(b);
        }
        points.swap(out);
    };
    const auto at_x = [](double x) {
        return [x](ScreenPoint a, ScreenPoint b) {
            return ScreenPoint{x, a.y_px + (x - a.x_px) / (b.x_px - a.x_px) * (b.y_px - a.y_px)};
        };
    };
    const auto at_y = [](double y) {
        return [y](ScreenPoint a, ScreenPoint b) {
            return ScreenPoint{a.x_px + (y - a.y_px) / (b.y_px - a.y_px) * (b.x_px - a.x_px), y};
        };
    };
    cut([&](ScreenPoint p) { return p.x_px >= box.x0_px; }, at_x(box.x0_px));
    if (!points.empty()) cut([&](ScreenPoint p) { return p.x_px <= box.x1_px; }, at_x(box.x1_px));
    if (!points.empty()) cut([&](ScreenPoint p) { return p.y_px >= box.y0_px; }, at_y(box.y0_px));
    if (!points.empty()) cut([&](ScreenPoint p) { return p.y_px <= box.y1_px; }, at_y(box.y1_px));
    return points;
}

// The hatch pattern: kHatchSpacingPx square, white, the line (x - y a
// multiple of the spacing, as the hatch's lines) opaque and the rest at the
// fill's share of it, so one textured pass draws fill and hatch together.
std::vector<std::uint8_t> hatchPattern() {
    constexpr int kFillAlpha = 119;  // the fill's 70 under the hatch's 150
    std::vector<std::uint8_t> rgba;
    for (int y = 0; y < kHatchSpacingPx; ++y) {
        for (int x = 0; x < kHatchSpacingPx; ++x) {
            const bool line = (x - y + kHatchSpacingPx) % kHatchSpacingPx == 0;
            rgba.insert(rgba.end(), {255, 255, 255, static_cast<std::uint8_t>(line ? 255 : kFillAlpha)});
        }
    }
    return rgba;
}

// Fill and hatch in one pass: each convex piece, cut to the viewport, drawn
// with the pattern one texel a pixel, anchored to the screen like the hatch
// lines it replaces.
void fillPatterned(ImDrawList* draw, const View& view, const std::vector<Trapezoid>& pieces, const ScreenBox& view_box,
                   ImTextureID pattern, ImU32 colour) {
    draw->PushTextureID(pattern);
    std::vector<ScreenPoint> screen;
    for (const Trapezoid& t : pieces) {
        screen.clear();
        for (const Vec2& c : t.corners()) screen.push_back(view.worldToScreenExact(c));
        if (!overlaps(boundsOf(screen), view_box)) continue;
        const std::vector<ScreenPoint> clipped = clipConvex(screen, view_box);
        if (clipped.size() < 3) continue;
        const int n = static_cast<int>(clipped.size());
        draw->PrimReserve(3 * (n - 2), n);
        const auto base = static_cast<ImDrawIdx>(draw->_VtxCurrentIdx);
        for (const ScreenPoint& p : clipped) {
            const ImVec2 pos(static_cast<float>(p.x_px), static_cast<float>(p.y_px));
            draw->PrimWriteVtx(pos, ImVec2(pos.x / kHatchSpacingPx, pos.y / kHatchSpacingPx), colour);
        }
        for (int k = 1; k + 1 < n; ++k) {
            draw->PrimWriteIdx(base);
            draw->PrimWriteIdx(static_cast<ImDrawIdx>(base + k));
            draw->PrimWriteIdx(static_cast<ImDrawIdx>(base + k + 1));
        }
    }
    draw->PopTextureID();
}

// A translucent fill of convex pieces that abut, drawn unfeathered so their
// shared edges leave no seams (with no pattern texture, as in the tests).
void fill(ImDrawList* draw, const View& view, const std::vector<Trapezoid>& pieces, const ScreenBox& view_box,
          ImU32 colour) {
    const ImDrawListFlags flags = draw->Flags;
    draw->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    std::vector<ScreenPoint> screen;
    std::vector<ImVec2> points;
    for (const Trapezoid& t : pieces) {
        screen.clear();
        for (const Vec2& c : t.corners()) screen.push_back(view.worldToScreenExact(c));
        if (!overlaps(boundsOf(screen), view_box)) continue;
        // Cut to the viewport, so that a piece far larger than it at a close
        // zoom draws what shows.
        const std::vector<ScreenPoint> clipped = clipConvex(screen, view_box);
        if (clipped.size() < 3) continue;
        points.clear();
        for (const ScreenPoint& p : clipped) points.emplace_back(static_cast<float>(p.x_px), static_cast<float>(p.y_px));
        draw->AddConvexPolyFilled(points.data(), static_cast<int>(points.size()), colour);
    }
    draw->Flags = flags;
}

void drawBarrier(ImDrawList* draw, const View& view, const Barrier& barrier, const std::vector<Trapezoid>& pieces,
                 bool selected, ImTextureID pattern, long& budget) {
    const std::vector<ScreenPoint> points = toScreen(view, barrier.vertices);
    const ScreenBox bounds = boundsOf(points);
    const ScreenBox view_box = view.visible(4.0);
    if (points.size() < 3 || !overlaps(bounds, view_box)) return;
    if (pattern) {
        fillPatterned(draw, view, pieces, view_box, pattern, barrierColour(barrier.kind, selected ? 220 : 150));
    } else {
        fill(draw, view, pieces, view_box, barrierColour(barrier.kind, selected ? 110 : 70));
        hatch(draw, points, bounds, view_box, barrierColour(barrier.kind, selected ? 220 : 150), budget);
    }
    const ImU32 edge = selected ? IM_COL32(255, 255, 255, 255) : barrierColour(barrier.kind);
    for (std::size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
        strokeEdge(draw, points[j], points[i], view_box, colours::kHalo, kEdgePx + 2.0f);
        strokeEdge(draw, points[j], points[i], view_box, edge, kEdgePx);
    }
    // Named where there is room for it.
    if (bounds.x1_px - bounds.x0_px > 40.0 || bounds.y1_px - bounds.y0_px > 24.0) {
        const ImVec2 at = labelPlace(barrier.vertices, view);
        const ImVec2 size = ImGui::CalcTextSize(barrier.name.c_str());
        if (at.x > view_box.x0_px && at.x < view_box.x1_px && at.y > view_box.y0_px && at.y < view_box.y1_px) {
            drawLabel(draw, ImVec2(at.x - 0.5f * size.x, at.y - 0.5f * size.y), colours::kText, barrier.name.c_str());
        }
    }
}

void drawBoundary(ImDrawList* draw, const View& view, const Polygon& boundary, bool selected) {
    const std::vector<ScreenPoint> points = toScreen(view, boundary);
    const ScreenBox view_box = view.visible(4.0);
    if (points.size() < 3) return;
    const ImU32 colour = selected ? IM_COL32(255, 255, 255, 255) : IM_COL32(255, 214, 90, 255);
    double along_px = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ScreenPoint a = points[i], b = points[(i + 1) % points.size()];
        strokeEdge(draw, a, b, view_box, IM_COL32(10, 12, 16, 150), kBoundaryPx + 2.0f);
        dashEdge(draw, a, b, along_px, view_box, colour, kBoundaryPx);
        along_px += std::hypot(b.x_px - a.x_px, b.y_px - a.y_px);
        if (!std::isfinite(along_px)) along_px = 0.0;
    }
}

}  // namespace

ImU32 barrierColour(BarrierKind kind, int alpha) {
    switch (kind) {
        case BarrierKind::Building: return IM_COL32(150, 170, 205, alpha);
        case BarrierKind::Stockpile: return IM_COL32(215, 140, 80, alpha);
        case BarrierKind::Berm: return IM_COL32(200, 175, 120, alpha);
        case BarrierKind::Other: break;
    }
    return IM_COL32(215, 120, 200, alpha);
}

namespace {

bool inGroup(const std::vector<Selection>& group, std::size_t barrier) {
    return std::any_of(group.begin(), group.end(), [&](const Selection& s) {
        return s.kind == ItemKind::Outline && s.index == static_cast<int>(barrier);
    });
}

}  // namespace

void fillHatched(ImDrawList* draw, const View& view, const std::vector<Trapezoid>& pieces, ImTextureID hatch,
                 ImU32 colour, ImU32 plain) {
    const ScreenBox view_box = view.visible(4.0);
    if (hatch) {
        fillPatterned(draw, view, pieces, view_box, hatch, colour);
    } else {
        fill(draw, view, pieces, view_box, plain);
    }
}

void drawOutlines(ImDrawList* draw, const View& view, const Scene& scene, const Selection& selection,
                  const std::vector<Selection>& group, const std::vector<std::vector<Trapezoid>>& fills,
                  MadeTexture& hatch, const TextureUploader& textures) {
    if (!hatch.tried && textures.create_pattern) {
        hatch.tried = true;
        hatch.id = textures.create_pattern(kHatchSpacingPx, hatchPattern().data());
    }
    const bool outline_selected = selection.kind == ItemKind::Outline;
    if (scene.site.boundary) {
        drawBoundary(draw, view, *scene.site.boundary, outline_selected && selection.index == kBoundary);
    }
    long budget = kHatchBudget;
    for (std::size_t i = 0; i < scene.barriers.size(); ++i) {
        drawBarrier(draw, view, scene.barriers[i], fills[i],
                    (outline_selected && selection.index == static_cast<int>(i)) || inGroup(group, i),
                    hatch.id, budget);
    }
}


void drawOutlineInProgress(ImDrawList* draw, const View& view, const Polygon& vertices, Vec2 cursor_m, bool boundary) {
    const ImU32 colour = boundary ? IM_COL32(255, 214, 90, 255) : IM_COL32(255, 255, 255, 255);
    const ScreenBox view_box = view.visible(4.0);
    std::vector<ScreenPoint> points = toScreen(view, vertices);
    points.push_back(view.worldToScreenExact(cursor_m));
    for (std::size_t i = 1; i < points.size(); ++i) {
        strokeEdge(draw, points[i - 1], points[i], view_box, colours::kHalo, kEdgePx + 2.0f);
        strokeEdge(draw, points[i - 1], points[i], view_box, colour, kEdgePx);
    }
    // The closing edge, faint, once there is a polygon to close.
    if (points.size() >= 3) strokeEdge(draw, points.back(), points.front(), view_box, IM_COL32(255, 255, 255, 90), 1.0f);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const ImVec2 p(static_cast<float>(points[i].x_px), static_cast<float>(points[i].y_px));
        if (p.x < view_box.x0_px || p.x > view_box.x1_px || p.y < view_box.y0_px || p.y > view_box.y1_px) continue;
        draw->AddRectFilled(ImVec2(p.x - 4, p.y - 4), ImVec2(p.x + 4, p.y + 4), colours::kHalo);
        draw->AddRectFilled(ImVec2(p.x - 3, p.y - 3), ImVec2(p.x + 3, p.y + 3), colour);
    }
}

void strokeWorldSegment(ImDrawList* draw, const View& view, Vec2 a_m, Vec2 b_m, ImU32 colour, float px) {
    strokeEdge(draw, view.worldToScreenExact(a_m), view.worldToScreenExact(b_m), view.visible(4.0), colour, px);
}

}  // namespace haulpath::ui
