#include "path_drawing.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "colours.h"

namespace haulpath::ui {

namespace {

struct Dash {
    float on_px = 0.0f;   // 0: solid
    float off_px = 0.0f;
};

constexpr Dash kSolid{};
constexpr Dash kVariantDash{11.0f, 7.0f};   // the other variant, when both are shown
constexpr Dash kReverseDots{3.0f, 4.0f};    // driving in reverse

constexpr float kArrowSpacingPx = 120.0f;
constexpr float kArrowSizePx = 6.0f;

float length(ImVec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
ImVec2 sub(ImVec2 a, ImVec2 b) { return ImVec2(a.x - b.x, a.y - b.y); }
ImVec2 add(ImVec2 a, ImVec2 b) { return ImVec2(a.x + b.x, a.y + b.y); }
ImVec2 scale(ImVec2 a, float s) { return ImVec2(a.x * s, a.y * s); }

void strokeDashed(ImDrawList* draw, const std::vector<ImVec2>& points, ImU32 colour, float thickness, Dash dash) {
    if (points.size() < 2) return;
    if (dash.on_px <= 0.0f) {
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, 0, thickness);
        return;
    }
    const float period_px = dash.on_px + dash.off_px;
    float phase_px = 0.0f;  // position within the current period
    for (std::size_t i = 1; i < points.size(); ++i) {
        const ImVec2 a = points[i - 1];
        const ImVec2 d = sub(points[i], a);
        const float seg_px = length(d);
        float done_px = 0.0f;
        while (done_px < seg_px) {
            const bool on = phase_px < dash.on_px;
            const float run_px = std::min(seg_px - done_px, (on ? dash.on_px : period_px) - phase_px);
            if (on && seg_px > 0.0f) {
                draw->AddLine(add(a, scale(d, done_px / seg_px)), add(a, scale(d, (done_px + run_px) / seg_px)),
                              colour, thickness);
            }
            done_px += run_px;
            phase_px += run_px;
            if (phase_px >= period_px) phase_px -= period_px;
        }
    }
}

void drawArrows(ImDrawList* draw, const std::vector<ImVec2>& points, ImU32 colour) {
    float since_px = kArrowSpacingPx * 0.5f;
    for (std::size_t i = 1; i < points.size(); ++i) {
        const ImVec2 d = sub(points[i], points[i - 1]);
        const float seg_px = length(d);
        since_px += seg_px;
        if (since_px < kArrowSpacingPx || seg_px <= 0.0f) continue;
        since_px = 0.0f;
        const ImVec2 dir = scale(d, 1.0f / seg_px);
        const ImVec2 side(-dir.y, dir.x);
        const ImVec2 tip = add(points[i], scale(dir, kArrowSizePx));
        const ImVec2 back = sub(points[i], scale(dir, kArrowSizePx));
        draw->AddTriangleFilled(tip, add(back, scale(side, kArrowSizePx)), sub(back, scale(side, kArrowSizePx)),
                                colour);
    }
}

// Samples a section, records the nearest point to the cursor, returns screen points.
std::vector<ImVec2> screenPoints(const View& view, const Path& path, double step_m, ImVec2 cursor_px,
                                 const PathHit& candidate, PathHit& hit) {
    const std::vector<Pose> samples = path.sample(step_m);
    std::vector<ImVec2> points;
    points.reserve(samples.size());
    double along_m = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (i > 0) along_m += norm(samples[i].position() - samples[i - 1].position());
        const ImVec2 p = view.worldToScreen(samples[i].position());
        points.push_back(p);
        const double distance_px = length(sub(p, cursor_px));
        if (distance_px <= kPathPickRadiusPx && (!hit.found || distance_px < hit.distance_px)) {
            hit = candidate;
            hit.found = true;
            hit.distance_px = distance_px;
            hit.along_m = along_m;
            hit.pose = samples[i];
        }
    }
    return points;
}

void drawVariant(ImDrawList* draw, const View& view, const VariantResult& variant, bool reverse_variant,
                 bool skip_outbound, Dash forward_dash, const RouteDrawStyle& style, int route_index,
                 ImVec2 cursor_px, PathHit& hit) {
    const double step_m = sampleStepM(view);
    const float thickness = style.selected ? 4.0f : 2.6f;
    const ImU32 colour = style.dimmed ? (style.colour & 0x00FFFFFFu) | (150u << 24) : style.colour;
    for (std::size_t s = 0; s < variant.sections.size(); ++s) {
        const Section& section = variant.sections[s];
        if (skip_outbound && section.kind == SectionKind::Outbound) continue;
        PathHit candidate;
        candidate.route = route_index;
        candidate.reverse_variant = reverse_variant;
        candidate.section = static_cast<int>(s);
        const auto points = screenPoints(view, section.path, step_m, cursor_px, candidate, hit);
        const Dash dash = section.gear == Gear::Reverse ? kReverseDots : forward_dash;
        strokeDashed(draw, points, colours::kHalo, thickness + 2.5f, dash);
        strokeDashed(draw, points, colour, thickness, dash);
        if (style.arrows) drawArrows(draw, points, colour);
    }
}

}  // namespace

double sampleStepM(const View& view) { return std::max(view.metresFromPixels(2.0), 0.05); }

double distanceAlongM(const Path& path, Vec2 point, double step_m) {
    const std::vector<Pose> samples = path.sample(step_m);
    double along_m = 0.0, best_along_m = 0.0, best_distance_m = -1.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (i > 0) along_m += norm(samples[i].position() - samples[i - 1].position());
        const double distance_m = norm(samples[i].position() - point);
        if (best_distance_m < 0.0 || distance_m < best_distance_m) {
            best_distance_m = distance_m;
            best_along_m = along_m;
        }
    }
    return best_along_m;
}

void drawRoute(ImDrawList* draw, const View& view, const RouteResult& route, int route_index,
               VariantShown shown, const RouteDrawStyle& style, ImVec2 cursor_px, PathHit& hit) {
    if (!route.error.empty()) return;
    const bool both = shown == VariantShown::Both;
    if (shown != VariantShown::Turntable) {
        // With both shown the outbound section, which the variants share, is drawn once.
        drawVariant(draw, view, route.reverse, true, both, both ? kVariantDash : kSolid, style, route_index,
                    cursor_px, hit);
    }
    if (shown != VariantShown::Reverse) {
        drawVariant(draw, view, route.turntable, false, false, kSolid, style, route_index, cursor_px, hit);
    }
}

void drawTurntable(ImDrawList* draw, const View& view, const DumpPoint& dump, const TurntableParams& turntable) {
    const ImVec2 centre = view.worldToScreen(dump.pose.position());
    const float radius_px = static_cast<float>(view.pixelsFromMetres(0.5 * turntable.diameter_m));
    draw->AddCircleFilled(centre, radius_px, colours::kTurntableFill, 48);
    draw->AddCircle(centre, radius_px, colours::kTurntableEdge, 48, 2.0f);
    // The deck's rails, along the exit direction, so the turn is readable.
    const ImVec2 dir = view.screenDirection(dump.pose.heading_rad);
    const ImVec2 side(-dir.y, dir.x);
    for (float offset : {-0.35f, 0.35f}) {
        const ImVec2 o = scale(side, offset * radius_px);
        draw->AddLine(add(centre, add(o, scale(dir, -0.9f * radius_px))),
                      add(centre, add(o, scale(dir, 0.9f * radius_px))), colours::kTurntableEdge, 1.0f);
    }
}

}  // namespace haulpath::ui
