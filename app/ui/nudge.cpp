#include "nudge.h"

#include <imgui.h>

#include "haulpath/scene/outline_edits.h"
#include "canvas.h"
#include "keys.h"
#include "multi_select.h"
#include "selection_edits.h"

namespace haulpath::ui {

namespace {

// The reverse point's pose as the route has it now, pinned or the rule's.
std::optional<Pose> reversePointNow(AppState& state, const RouteKey& route, bool& pinned) {
    if (const Pose* pose = selectedPose(state.doc.scene(), state.ui.selection)) {
        pinned = true;
        return *pose;
    }
    pinned = false;
    const Solution& solution = state.doc.solution();
    const int r = findRoute(solution, route);
    if (r < 0 || !solution.routes[r].reverse.solved()) return std::nullopt;
    return solution.routes[r].reverse.reverse_point;
}

}  // namespace

bool nudgeSelection(AppState& state, Vec2 by_m, double turn_rad) {
    const Selection& sel = state.ui.selection;
    switch (sel.kind) {
        case ItemKind::None: return false;
        case ItemKind::Outline: {
            if (turn_rad != 0.0) return false;
            const Polygon* vertices = outline(state.doc.scene(), sel.index);
            if (!vertices) return false;
            bool moved = false;
            state.doc.edit(sel.index == kBoundary ? kSitePart : kBarriersPart, [&](Scene& s) {
                moved = sel.vertex >= 0 && sel.vertex < static_cast<int>(vertices->size())
                            ? move_vertex(s, sel.index, sel.vertex, (*vertices)[sel.vertex] + by_m)
                            : move_outline(s, sel.index, by_m);
            });
            return moved;
        }
        case ItemKind::ReversePoint: {
            bool pinned = false;
            const std::optional<Pose> now = reversePointNow(state, sel.route, pinned);
            if (!now) return false;
            Pose to = movedReversePoint(state.doc.scene(), sel.route, *now, pinned, now->position() + by_m);
            to.heading_rad = wrap_two_pi(to.heading_rad + turn_rad);
            setReversePoint(state.doc, sel.route, to);
            return true;
        }
        case ItemKind::Entry:
        case ItemKind::Exit:
        case ItemKind::Dump:
        case ItemKind::Waypoint: {
            const Pose* now = selectedPose(state.doc.scene(), sel);
            if (!now) return false;
            const Pose to{now->x_m + by_m.x_m, now->y_m + by_m.y_m, wrap_two_pi(now->heading_rad + turn_rad)};
            return setSelectedPose(state.doc, sel, to);
        }
    }
    return false;
}

void handleNudgeKeys(AppState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || ImGui::IsAnyItemActive() || state.ui.selection.kind == ItemKind::None) return;
    const int east = (ImGui::IsKeyPressed(keys::kRight) ? 1 : 0) - (ImGui::IsKeyPressed(keys::kLeft) ? 1 : 0);
    const int north = (ImGui::IsKeyPressed(keys::kUp) ? 1 : 0) - (ImGui::IsKeyPressed(keys::kDown) ? 1 : 0);
    if (io.KeyAlt) {
        if (east == 0) return;
        // Right turns clockwise, as the bearing grows.
        const double turn_rad = -east * rad_from_deg(io.KeyShift ? kTurnShiftDeg : kTurnDeg);
        validateGroup(state.ui);
        const Selection& sel = state.ui.selection;
        // Several items, or a barrier, turn about their middle; a point alone
        // turns where it stands.
        if (!state.ui.group.empty() || (sel.kind == ItemKind::Outline && sel.vertex < 0 && sel.index != kBoundary)) {
            turnSelectedItems(state, turn_rad);
        } else {
            nudgeSelection(state, {}, turn_rad);
        }
        return;
    }
    if (east == 0 && north == 0) return;
    const double step_m = io.KeyCtrl ? kNudgeCtrlM : io.KeyShift ? kNudgeShiftM : kNudgeM;
    const Vec2 by_m{east * step_m, north * step_m};
    if (nudgeSelection(state, by_m, 0.0)) moveOthersBy(state, state.ui.selection, by_m);
}

}  // namespace haulpath::ui
