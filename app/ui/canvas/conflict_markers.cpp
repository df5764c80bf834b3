#include "canvas/conflict_markers.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "canvas/backdrop.h"
#include "widgets/colours.h"
#include "haulpath/site/body.h"

namespace haulpath::ui {

namespace {

constexpr ImU32 kConflict = IM_COL32(255, 70, 60, 255);
constexpr ImU32 kConflictFill = IM_COL32(255, 70, 60, 60);

// The rear axle's pose `along_m` into the trip.
Pose poseInTrip(const VariantResult& variant, const Conflict& conflict) {
    if (conflict.section < 0 || conflict.section >= static_cast<int>(variant.sections.size())) return {};
    return variant.sections[conflict.section].path.pose_at(conflict.along_m - variant.section_start_m(conflict.section));
}

// The rear axle's pose `along_m` into the plain trip of a variant with no
// clear path.
Pose poseInPlainTrip(const VariantPlanning& planning, const Conflict& conflict) {
    if (conflict.section < 0 || conflict.section >= static_cast<int>(planning.plain.size())) return {};
    double start_m = 0.0;
    for (int s = 0; s < conflict.section; ++s) start_m += planning.plain[static_cast<std::size_t>(s)].length_m();
    return planning.plain[static_cast<std::size_t>(conflict.section)].pose_at(conflict.along_m - start_m);
}

void drawConflictAt(ImDrawList* draw, const View& view, const BodyShape& body, const Pose& pose,
                    const Conflict& conflict) {
    const std::array<Vec2, 4> corners = body_corners(body, pose);
    ImVec2 screen[4];
    bool any = false;
    for (int i = 0; i < 4; ++i) {
        screen[i] = view.worldToScreen(corners[i]);
        any = any || view.visible(50.0).contains(screen[i]);
    }
    const ImVec2 at = view.worldToScreen(conflict.at);
    if (!any && !view.visible(50.0).contains(at)) return;
    // A rectangle is convex, so ImGui's convex fill serves.
    draw->AddConvexPolyFilled(screen, 4, kConflictFill);
    draw->AddPolyline(screen, 4, kConflict, ImDrawFlags_Closed, 2.0f);
    if (!view.visible(50.0).contains(at)) return;
    draw->AddCircle(at, 9.0f, colours::kHalo, 20, 4.0f);
    draw->AddCircle(at, 9.0f, kConflict, 20, 2.5f);
    drawLabel(draw, ImVec2(at.x + 12.0f, at.y - 20.0f), kConflict, conflictText(conflict).c_str());
}

void drawConflict(ImDrawList* draw, const View& view, const BodyShape& body, const VariantResult& variant,
                  const Conflict& conflict) {
    drawConflictAt(draw, view, body, poseInTrip(variant, conflict), conflict);
}

// A variant with no clear path: the first place its plain path is stopped,
// on the faint path the canvas draws for it; once where several routes are
// stopped at one place by one obstacle (the routes of a walled-in entry).
void drawStopped(ImDrawList* draw, const View& view, const BodyShape& body, const VariantResult& variant,
                 std::vector<std::pair<ImVec2, int>>& drawn) {
    if (variant.solved() || variant.planning.plain_conflicts.empty()) return;
    const Conflict& first = variant.planning.plain_conflicts.front();
    const ImVec2 at = view.worldToScreen(first.at);
    for (const auto& [p, obstacle] : drawn)
        if (obstacle == first.obstacle && std::fabs(p.x - at.x) < 24.0f && std::fabs(p.y - at.y) < 24.0f) return;
    drawn.emplace_back(at, first.obstacle);
    drawConflictAt(draw, view, body, poseInPlainTrip(variant.planning, first), first);
}

}  // namespace

void drawTurntableMisfit(ImDrawList* draw, const View& view, const DumpPoint& dump, const TurntableFit& fit) {
    if (fit.fits()) return;
    const ImVec2 at = view.worldToScreen(dump.pose.position());
    const float r_px = static_cast<float>(view.pixelsFromMetres(fit.body_reach_m));
    if (!view.visible(r_px + 60.0).contains(at) || r_px > 4.0f * (view.size().x + view.size().y)) return;
    draw->AddCircle(at, r_px, kConflict, 0, 1.5f);
    drawLabel(draw, ImVec2(at.x + r_px + 4.0f, at.y + 6.0f), kConflict, "truck does not fit the turntable");
}

std::string conflictText(const Conflict& conflict) {
    if (conflict.obstacle == kBoundary) {
        if (conflict.overlapping) return "leaves the boundary";
        char text[64];
        std::snprintf(text, sizeof text, "boundary %.2f m", conflict.clearance_m);
        return text;
    }
    if (conflict.overlapping) return conflict.obstacle_name + ": overlaps";
    char text[32];
    std::snprintf(text, sizeof text, " %.2f m", conflict.clearance_m);
    return conflict.obstacle_name + text;
}

void drawConflicts(ImDrawList* draw, const View& view, const Scene& scene, const Solution& solution,
                   VariantShown shown) {
    const BodyShape body = body_shape(scene.truck);
    std::vector<std::pair<ImVec2, int>> stopped;
    for (const RouteResult& route : solution.routes) {
        if (shown != VariantShown::Reverse) {
            for (const Conflict& c : route.turntable.clearance.conflicts) drawConflict(draw, view, body, route.turntable, c);
            drawStopped(draw, view, body, route.turntable, stopped);
        }
        if (shown != VariantShown::Turntable) {
            for (const Conflict& c : route.reverse.clearance.conflicts) drawConflict(draw, view, body, route.reverse, c);
            drawStopped(draw, view, body, route.reverse, stopped);
        }
    }
}

}  // namespace haulpath::ui
