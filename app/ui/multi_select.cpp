#include "multi_select.h"

#include <algorithm>

#include "selection_edits.h"

namespace haulpath::ui {

namespace {

bool inside(Vec2 p, Vec2 lo, Vec2 hi) { return p.x_m >= lo.x_m && p.x_m <= hi.x_m && p.y_m >= lo.y_m && p.y_m <= hi.y_m; }

}  // namespace

bool sameItem(const Selection& a, const Selection& b) {
    if (a.kind != b.kind) return false;
    switch (a.kind) {
        case ItemKind::None: return true;
        case ItemKind::Entry:
        case ItemKind::Exit:
        case ItemKind::Dump: return a.index == b.index;
        case ItemKind::Waypoint: return a.route == b.route && a.list == b.list && a.waypoint == b.waypoint;
        case ItemKind::ReversePoint: return a.route == b.route;
        case ItemKind::Outline: return a.index == b.index && a.vertex == b.vertex;
    }
    return false;
}

bool isInSelection(const UiState& ui, const Selection& item) {
    if (sameItem(ui.selection, item)) return true;
    return std::any_of(ui.group.begin(), ui.group.end(), [&](const Selection& s) { return sameItem(s, item); });
}

void validateGroup(UiState& ui) {
    if (!ui.group.empty() && !sameItem(ui.selection, ui.group_leader)) ui.group.clear();
}

void pickItem(UiState& ui, const Selection& item, bool toggle) {
    validateGroup(ui);
    const bool shift = toggle;
    const auto in_group = std::find_if(ui.group.begin(), ui.group.end(), [&](const Selection& s) { return sameItem(s, item); });
    if (shift && ui.selection.kind != ItemKind::None && ui.selection.kind != ItemKind::Outline) {
        if (sameItem(ui.selection, item)) {
            // Shift+click on the leader takes it out; the last other one leads.
            if (!ui.group.empty()) {
                ui.selection = ui.group.back();
                ui.group.pop_back();
            }
        } else if (in_group != ui.group.end()) {
            ui.group.erase(in_group);
        } else {
            ui.group.push_back(ui.selection);
            ui.selection = item;
        }
    } else if (in_group != ui.group.end()) {
        // Pressed inside the group: it leads, the group stays to be dragged.
        *in_group = ui.selection;
        ui.selection = item;
    } else if (!sameItem(ui.selection, item)) {
        ui.group.clear();
        ui.selection = item;
    }
    ui.group_leader = ui.selection;
}

void selectInBox(AppState& state, Vec2 corner_a_m, Vec2 corner_b_m, bool add) {
    const Vec2 lo{std::min(corner_a_m.x_m, corner_b_m.x_m), std::min(corner_a_m.y_m, corner_b_m.y_m)};
    const Vec2 hi{std::max(corner_a_m.x_m, corner_b_m.x_m), std::max(corner_a_m.y_m, corner_b_m.y_m)};
    UiState& ui = state.ui;
    validateGroup(ui);
    std::vector<Selection> items;
    if (add && ui.selection.kind != ItemKind::None && ui.selection.kind != ItemKind::Outline) {
        items.push_back(ui.selection);
        items.insert(items.end(), ui.group.begin(), ui.group.end());
    }
    const auto take = [&](const Selection& s) {
        if (std::none_of(items.begin(), items.end(), [&](const Selection& t) { return sameItem(s, t); })) items.push_back(s);
    };
    const Scene& scene = state.doc.scene();
    for (std::size_t i = 0; i < scene.pairs.size(); ++i) {
        if (inside(scene.pairs[i].entry.position(), lo, hi)) take(pointSelection(ItemKind::Entry, static_cast<int>(i)));
        if (inside(scene.pairs[i].exit.position(), lo, hi)) take(pointSelection(ItemKind::Exit, static_cast<int>(i)));
    }
    for (std::size_t i = 0; i < scene.dumps.size(); ++i)
        if (inside(scene.dumps[i].pose.position(), lo, hi)) take(pointSelection(ItemKind::Dump, static_cast<int>(i)));
    for (const RouteSettings& route : scene.routes) {
        for (WaypointList list : {WaypointList::InboundTurntable, WaypointList::InboundReverse, WaypointList::Outbound}) {
            const std::vector<Pose>& poses = waypoint_list(route.waypoints, list);
            for (std::size_t w = 0; w < poses.size(); ++w) {
                if (inside(poses[w].position(), lo, hi))
                    take(routeSelection(ItemKind::Waypoint, {route.pair, route.dump}, list, static_cast<int>(w)));
            }
        }
        if (route.reverse_point && inside(route.reverse_point->position(), lo, hi))
            take(routeSelection(ItemKind::ReversePoint, {route.pair, route.dump}));
    }
    ui.group.clear();
    if (items.empty()) {
        ui.selection = Selection{};
    } else {
        ui.selection = items.front();
        ui.group.assign(items.begin() + 1, items.end());
    }
    ui.group_leader = ui.selection;
}

void moveOthersBy(AppState& state, const Selection& moved, Vec2 by_m) {
    UiState& ui = state.ui;
    validateGroup(ui);
    if (ui.group.empty() || (by_m.x_m == 0.0 && by_m.y_m == 0.0)) return;
    std::vector<Selection> others = ui.group;
    if (!sameItem(ui.selection, moved)) others.push_back(ui.selection);
    for (const Selection& item : others) {
        if (sameItem(item, moved)) continue;
        const Pose* now = selectedPose(state.doc.scene(), item);
        if (!now) continue;  // gone since (an undo), or a reverse point the rule places
        setSelectedPose(state.doc, item, Pose{now->x_m + by_m.x_m, now->y_m + by_m.y_m, now->heading_rad});
    }
}

}  // namespace haulpath::ui
