#include "canvas/tools/via_knobs.h"

#include <algorithm>

#include "document/route_colours.h"
#include "widgets/colours.h"
#include "haulpath/scene/limits.h"
#include "haulpath/scene/scene_edits.h"
#include "canvas/crowded.h"
#include "canvas/handles.h"

namespace haulpath::ui {
namespace {

// A knob's identity: route, variant and place in the variant's list.
constexpr int kVariantSlots = 100000;
constexpr int kRouteSlots = 2 * kVariantSlots;

HandleStyle viaStyle(ImU32 colour) {
    HandleStyle style;
    style.fill = colour;
    style.radius_px = 4.0f;
    style.arm_px = 20.0f;
    style.hollow = true;
    return style;
}

void selectWaypoint(CanvasState& ui, const ViaDrag& drag) {
    ui.selection = Selection{};
    ui.selection.kind = ItemKind::Waypoint;
    ui.selection.route = drag.route;
    ui.selection.list = drag.list;
    ui.selection.waypoint = drag.waypoint;
    ui.selected_route = drag.route;
}

// The dragged knob moved to `pose`: the first move adds the user waypoint,
// later ones move it.
void moveDragged(Document& doc, CanvasState& ui, ViaDrag& drag, const Pose& moved) {
    Pose pose = moved;
    pose.x_m = std::clamp(pose.x_m, limits::kCoordinateM.min, limits::kCoordinateM.max);
    pose.y_m = std::clamp(pose.y_m, limits::kCoordinateM.min, limits::kCoordinateM.max);
    drag.pose = pose;
    if (drag.waypoint < 0) {
        doc.edit(kRoutesPart, [&](Scene& s) {
            drag.waypoint = insert_waypoint(s, drag.route.pair, drag.route.dump, drag.list, drag.insert_at, pose);
        });
        selectWaypoint(ui, drag);
        ui.status = "Via-point made a waypoint of " + drag.route.pair + " \xe2\x86\x92 " + drag.route.dump;
        return;
    }
    doc.edit(kRoutesPart, [&](Scene& s) {
        std::vector<Pose>& list = waypoint_list(s.route_settings_for_edit(drag.route.pair, drag.route.dump).waypoints,
                                                drag.list);
        if (drag.waypoint < static_cast<int>(list.size())) list[static_cast<std::size_t>(drag.waypoint)] = pose;
    });
}

}  // namespace

void drawViaKnobs(Document& doc, CanvasState& ui, ViaDrag& drag, bool interactive) {
    const Solution& solution = doc.solution();
    const std::vector<int> colour_of_route = routeColourIndices(ui.route_colours, solution);
    ImGui::PushID("planned-via");
    bool grabbed_now = false;
    const bool few = !crowded(solution);
    for (std::size_t r = 0; r < solution.routes.size(); ++r) {
        const RouteResult& route = solution.routes[r];
        if (!few && !(RouteKey{route.pair, route.dump} == ui.selected_route)) continue;
        const ImU32 colour = colours::route(colour_of_route[r]);
        for (const bool reverse : {false, true}) {
            if (reverse ? ui.variant == VariantShown::Turntable : ui.variant == VariantShown::Reverse) continue;
            const VariantResult& variant = reverse ? route.reverse : route.turntable;
            // With both variants shown the shared outbound's via-points are the turntable's.
            const bool skip_outbound = reverse && ui.variant == VariantShown::Both;
            for (std::size_t i = 0; i < variant.planning.via.size(); ++i) {
                const PlannedVia& via = variant.planning.via[i];
                if (skip_outbound && via.section == SectionKind::Outbound) continue;
                const int slot = static_cast<int>(r) * kRouteSlots + (reverse ? kVariantSlots : 0) + static_cast<int>(i);
                if (drag.active && drag.slot == slot) continue;
                const std::optional<WaypointList> list = waypoint_list_of_section(via.section, reverse);
                if (!list) continue;
                ImGui::PushID(slot);
                Pose pose = via.pose;
                const HandleEvents events = directedPointHandle("via", pose, ui.view, viaStyle(colour), ui.drag);
                if (interactive && events.activated) {
                    drag = ViaDrag{true, slot, RouteKey{route.pair, route.dump}, *list, via.before_waypoint, -1, via.pose};
                    ui.selected_route = drag.route;
                    grabbed_now = true;
                }
                if (interactive && events.changed && drag.active && drag.slot == slot) moveDragged(doc, ui, drag, pose);
                ImGui::PopID();
            }
        }
    }
    // The knob being dragged keeps its identity, and stays under the cursor,
    // while its route re-plans round it.
    if (drag.active && !grabbed_now) {
        ImGui::PushID(drag.slot);
        Pose pose = drag.pose;
        const int r = findRoute(solution, drag.route);
        const ImU32 colour = r >= 0 ? colours::route(colour_of_route[static_cast<std::size_t>(r)]) : colours::kText;
        const HandleEvents events = directedPointHandle("via", pose, ui.view, viaStyle(colour), ui.drag);
        if (interactive && events.changed) moveDragged(doc, ui, drag, pose);
        if (!events.active && !events.activated) drag = ViaDrag{};
        ImGui::PopID();
    }
    ImGui::PopID();
}

}  // namespace haulpath::ui
