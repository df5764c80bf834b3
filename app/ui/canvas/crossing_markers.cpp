#include "canvas/crossing_markers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_set>
#include <utility>
#include <vector>

#include "canvas/backdrop.h"
#include "canvas/screen_cells.h"
#include "widgets/colours.h"

namespace haulpath::ui {

namespace {

constexpr ImU32 kSharedBand = IM_COL32(255, 70, 60, 110);
constexpr float kRingPx = 7.0f;
constexpr float kLabelCellPx = 36.0f;
constexpr float kBandCellPx = 6.0f;
// Marks further off screen than this are not drawn; points nearer are, so a
// band that leaves the screen is not cut short at its edge.
constexpr float kMarkMarginPx = 60.0f;

// A stretch along route a's trip, in steps of four pixels (at most a
// thousand over the stretch), the parts far off screen left out.
void drawBand(ImDrawList* draw, const View& view, const VariantResult& v, const SharedStretch& s) {
    const double length_m = s.length_m();
    if (!(length_m > 0.0)) return;
    const double step_m = std::max({view.metresFromPixels(4.0), length_m / 1000.0, 1e-3});
    const int steps = std::max(1, static_cast<int>(std::ceil(length_m / step_m)));
    const float width_px = std::max(6.0f, static_cast<float>(view.pixelsFromMetres(2.0)));
    std::vector<ImVec2> run;
    const auto flush = [&]() {
        if (run.size() >= 2) draw->AddPolyline(run.data(), static_cast<int>(run.size()), kSharedBand, 0, std::min(width_px, 40.0f));
        run.clear();
    };
    for (int k = 0; k <= steps; ++k) {
        const ImVec2 p = view.worldToScreen(v.pose_at(s.from_a_m + length_m * k / steps).position());
        if (view.visible(kMarkMarginPx).contains(p)) {
            run.push_back(p);
        } else {
            flush();
        }
    }
    flush();
}

// The bands already drawn, by the screen cells of their two ends.
class DrawnBands {
public:
    explicit DrawnBands(float cell_px) : cell_px_(cell_px) {}
    bool take(ImVec2 from, ImVec2 to) { return seen_.insert(key(from) * 0x9e3779b97f4a7c15ULL ^ key(to)).second; }

private:
    // Far off screen (or not a number) is one cell.
    std::uint64_t key(ImVec2 at) const {
        const auto cell = [&](float v) {
            const float c = std::floor(v / cell_px_);
            return static_cast<std::uint32_t>(static_cast<std::int32_t>(c >= -1e6f && c <= 1e6f ? c : -1e6f - 1.0f));
        };
        return (static_cast<std::uint64_t>(cell(at.x)) << 32) | cell(at.y);
    }
    float cell_px_;
    std::unordered_set<std::uint64_t> seen_;
};

// Whether a variant's marks are too many to draw them all: then only the
// selected route's are drawn.
bool tooManyMarks(const RouteCrossings& c) { return c.crossings.size() + c.shared.size() > kMarksDrawnAll; }

// Draws the variant's marks, or the selected route's alone when crowded;
// true when some were left out so.
bool drawVariant(ImDrawList* draw, const View& view, const Solution& solution, CrossingVariant variant, bool label_variant,
                 int selected_route, ScreenCells& rings, ScreenCells& labels, DrawnBands& bands,
                 const std::vector<WidgetRect>& names) {
    const RouteCrossings& c = solution.crossings(variant);
    const bool only_selected = tooManyMarks(c);
    // What the lists hold of a route solved again since is where it was.
    const auto shown = [&](int a, int b) {
        return (!only_selected || a == selected_route || b == selected_route) && c.route_current(a) &&
               c.route_current(b);
    };
    for (const SharedStretch& s : c.shared) {
        if (!shown(s.route_a, s.route_b)) continue;
        // A band between the same two places as one drawn already adds nothing.
        if (!bands.take(view.worldToScreen(s.from), view.worldToScreen(s.to))) continue;
        const RouteResult& r = solution.routes[s.route_a];
        drawBand(draw, view, r.variant(variant), s);
    }
    const char* suffix = !label_variant ? "" : variant == CrossingVariant::Turntable ? " T" : " R";
    const auto mark = [&](const RouteCrossing& x, ImVec2 at) {
        if (!rings.take(at)) return;
        const ImU32 colour = x.flagged ? colours::kCrossingFlagged : colours::kCrossingAccepted;
        draw->AddCircleFilled(at, kRingPx, IM_COL32(0, 0, 0, 110), 16);
        draw->AddCircle(at, kRingPx, colours::kHalo, 16, 4.0f);
        draw->AddCircle(at, kRingPx, colour, 16, 2.0f);
        char text[48];
        if (x.touching) {
            std::snprintf(text, sizeof text, "touch%s", suffix);
        } else {
            std::snprintf(text, sizeof text, "%.0f\xc2\xb0%s", x.angle_deg, suffix);
        }
        const ImVec2 label_at(at.x + kRingPx + 3.0f, at.y + 2.0f);
        const ImVec2 size = ImGui::CalcTextSize(text);
        const bool on_a_name = std::any_of(names.begin(), names.end(), [&](const WidgetRect& r) {
            return label_at.x < r.max.x && r.min.x < label_at.x + size.x && label_at.y < r.max.y &&
                   r.min.y < label_at.y + size.y;
        });
        if (!on_a_name && labels.take(label_at)) drawLabel(draw, label_at, colour, text);
    };
    // Flagged crossings first, so that where marks crowd those are the ones
    // shown; the others wait for a second pass over those on screen alone.
    const ScreenBox box = view.visible(kMarkMarginPx);
    std::vector<std::pair<const RouteCrossing*, ImVec2>> accepted;
    for (const RouteCrossing& x : c.crossings) {
        if (!shown(x.route_a, x.route_b)) continue;
        const ImVec2 at = view.worldToScreen(x.at);
        if (!box.contains(at)) continue;
        if (x.flagged) {
            mark(x, at);
        } else {
            accepted.emplace_back(&x, at);
        }
    }
    for (const auto& [x, at] : accepted) mark(*x, at);
    return only_selected;
}

}  // namespace

bool drawCrossings(ImDrawList* draw, const View& view, const Solution& solution, VariantShown shown,
                   int selected_route, const std::vector<WidgetRect>& names) {
    const bool both = shown == VariantShown::Both;
    // A ring's cell is about its width; a label's about its own size.
    const ScreenBox box = view.visible(kMarkMarginPx);
    ScreenCells rings(box, kRingPx * 1.5f), labels(box, kLabelCellPx);
    DrawnBands bands(kBandCellPx);
    bool left_out = false;
    if (shown != VariantShown::Reverse)
        left_out |= drawVariant(draw, view, solution, CrossingVariant::Turntable, both, selected_route, rings, labels,
                                bands, names);
    if (shown != VariantShown::Turntable)
        left_out |= drawVariant(draw, view, solution, CrossingVariant::Reverse, both, selected_route, rings, labels,
                                bands, names);
    return left_out;
}

void drawCrowdedNote(ImDrawList* draw, const View& view) {
    const char* text = "Too many crossings to mark them all: those of the selected route are marked";
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at(view.origin().x + 16.0f, view.origin().y + view.size().y - 110.0f - size.y);
    draw->AddRectFilled(ImVec2(at.x - 6.0f, at.y - 4.0f), ImVec2(at.x + size.x + 6.0f, at.y + size.y + 4.0f),
                        colours::kPanelShade, 4.0f);
    draw->AddText(at, colours::kTextDim, text);
}

}  // namespace haulpath::ui
