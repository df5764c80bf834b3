#include "canvas/tools/nudge.h"

#include <imgui.h>

#include "haulpath/scene/outline_edits.h"
#include "document/route_colours.h"
#include "widgets/keys.h"
#include "canvas/tools/multi_select.h"
#include "document/selection_edits.h"

namespace haulpath::ui {

namespace {

// The reverse point's pose as the route has it now, pinned or the rule's.
std::optional<Pose> reversePointNow(Document& doc, CanvasState& ui, const RouteKey& route, bool& pinned) {
    if (const Pose* pose = selectedPose(doc.scene(), ui.selection)) {
        pinned = true;
        return *pose;
    }
    pinned = false;
    const Solution& solution = doc.solution();
    const int r = findRoute(solution, route);
    if (r < 0 || !solution.routes[r].reverse.solved()) return std::nullopt;
    return solution.routes[r].reverse.reverse_point;
}

}  // namespace

bool nudgeSelection(Document& doc, CanvasState& ui, Vec2 by_m, double turn_rad) {
    const Selection& sel = ui.selection;
    switch (sel.kind) {
        case ItemKind::None: return false;
        case ItemKind::Outline: {
            if (turn_rad != 0.0) return false;
            const Polygon* vertices = outline(doc.scene(), sel.index);
            if (!vertices) return false;
            bool moved = false;
            doc.edit(sel.index == kBoundary ? kSitePart : kBarriersPart, [&](Scene& s) {
                moved = sel.vertex >= 0 && sel.vertex < static_cast<int>(vertices->size())
                            ? move_vertex(s, sel.index, sel.vertex, (*vertices)[sel.vertex] + by_m)
                            : move_outline(s, sel.index, by_m);
            });
            return moved;
        }
        case ItemKind::ReversePoint: {
            bool pinned = false;
            const std::optional<Pose> now = reversePointNow(doc, ui, sel.route, pinned);
            if (!now) return false;
            Pose to = movedReversePoint(doc.scene(), sel.route, *now, pinned, now->position() + by_m);
            to.heading_rad = wrap_two_pi(to.heading_rad + turn_rad);
            setReversePoint(doc, sel.route, to);
            return true;
        }
        case ItemKind::Entry:
        case ItemKind::Exit:
        case ItemKind::Dump:
        case ItemKind::Waypoint: {
            const Pose* now = selectedPose(doc.scene(), sel);
            if (!now) return false;
            const Pose to{now->x_m + by_m.x_m, now->y_m + by_m.y_m, wrap_two_pi(now->heading_rad + turn_rad)};
            return setSelectedPose(doc, sel, to);
        }
    }
    return false;
}

void handleNudgeKeys(Document& doc, CanvasState& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || ImGui::IsAnyItemActive() || ui.selection.kind == ItemKind::None) return;
    const int east = (ImGui::IsKeyPressed(keys::kRight) ? 1 : 0) - (ImGui::IsKeyPressed(keys::kLeft) ? 1 : 0);
    const int north = (ImGui::IsKeyPressed(keys::kUp) ? 1 : 0) - (ImGui::IsKeyPressed(keys::kDown) ? 1 : 0);
    if (io.KeyAlt) {
        if (east == 0) return;
        // Right turns clockwise, as the bearing grows.
        const double turn_rad = -east * rad_from_deg(io.KeyShift ? kTurnShiftDeg : kTurnDeg);
        validateGroup(ui);
        const Selection& sel = ui.selection;
        // Several items, or a barrier, turn about their middle; a point alone
        // turns where it stands.
        if (!ui.group.empty() || (sel.kind == ItemKind::Outline && sel.vertex < 0 && sel.index != kBoundary)) {
            turnSelectedItems(doc, ui, turn_rad);
        } else {
            nudgeSelection(doc, ui, {}, turn_rad);
        }
        return;
    }
    if (east == 0 && north == 0) return;
    const double step_m = io.KeyCtrl ? kNudgeCtrlM : io.KeyShift ? kNudgeShiftM : kNudgeM;
    const Vec2 by_m{east * step_m, north * step_m};
    if (nudgeSelection(doc, ui, by_m, 0.0)) moveOthersBy(doc, ui, ui.selection, by_m);
}

}  // namespace haulpath::ui
