#include "canvas/tools/multi_select.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "haulpath/scene/outline_edits.h"
#include "document/selection_edits.h"

namespace haulpath::ui {

namespace {

bool inside(Vec2 p, Vec2 lo, Vec2 hi) { return p.x_m >= lo.x_m && p.x_m <= hi.x_m && p.y_m >= lo.y_m && p.y_m <= hi.y_m; }

// A whole barrier joins a group; a vertex or the boundary is edited alone.
bool groupable(const Selection& s) {
    if (s.kind == ItemKind::Outline) return s.vertex < 0 && s.index != kBoundary;
    return s.kind != ItemKind::None;
}

// An entry and an exit name the same pair: one item, so that it is deleted
// or copied once.
Selection pairAsOne(Selection s) {
    if (s.kind == ItemKind::Exit) s.kind = ItemKind::Entry;
    return s;
}

std::vector<Selection> distinctItems(std::vector<Selection> items) {
    std::vector<Selection> out;
    for (const Selection& item : items) {
        const Selection one = pairAsOne(item);
        if (std::none_of(out.begin(), out.end(), [&](const Selection& s) { return sameItem(s, one); }))
            out.push_back(one);
    }
    return out;
}

// A pinned reverse point goes with its dump (move_dump carries it): when the
// dump is selected too, moving or turning the dump is all it needs.
bool carriedByDump(const Scene& scene, const std::vector<Selection>& items, const Selection& item) {
    if (item.kind != ItemKind::ReversePoint) return false;
    return std::any_of(items.begin(), items.end(), [&](const Selection& s) {
        return s.kind == ItemKind::Dump && s.index >= 0 && s.index < static_cast<int>(scene.dumps.size()) &&
               scene.dumps[s.index].name == item.route.dump;
    });
}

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

bool isInSelection(const CanvasState& ui, const Selection& item) {
    if (sameItem(ui.selection, item)) return true;
    return std::any_of(ui.group.begin(), ui.group.end(), [&](const Selection& s) { return sameItem(s, item); });
}

void validateGroup(CanvasState& ui) {
    if (!ui.group.empty() && !sameItem(ui.selection, ui.group_leader)) ui.group.clear();
}

void pickItem(CanvasState& ui, const Selection& item, bool toggle) {
    validateGroup(ui);
    const bool shift = toggle;
    const auto in_group = std::find_if(ui.group.begin(), ui.group.end(), [&](const Selection& s) { return sameItem(s, item); });
    if (shift && groupable(ui.selection) && groupable(item)) {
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

void selectInBox(Document& doc, CanvasState& ui, Vec2 corner_a_m, Vec2 corner_b_m, bool add) {
    const Vec2 lo{std::min(corner_a_m.x_m, corner_b_m.x_m), std::min(corner_a_m.y_m, corner_b_m.y_m)};
    const Vec2 hi{std::max(corner_a_m.x_m, corner_b_m.x_m), std::max(corner_a_m.y_m, corner_b_m.y_m)};
    validateGroup(ui);
    std::vector<Selection> items;
    if (add && groupable(ui.selection)) {
        items.push_back(ui.selection);
        items.insert(items.end(), ui.group.begin(), ui.group.end());
    }
    const auto take = [&](const Selection& s) {
        if (std::none_of(items.begin(), items.end(), [&](const Selection& t) { return sameItem(s, t); })) items.push_back(s);
    };
    const Scene& scene = doc.scene();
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
    for (std::size_t i = 0; i < scene.barriers.size(); ++i) {
        const Polygon& vertices = scene.barriers[i].vertices;
        if (std::all_of(vertices.begin(), vertices.end(), [&](Vec2 v) { return inside(v, lo, hi); }))
            take(outlineSelection(static_cast<int>(i)));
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

void moveOthersBy(Document& doc, CanvasState& ui, const Selection& moved, Vec2 by_m) {
    validateGroup(ui);
    if (ui.group.empty() || (by_m.x_m == 0.0 && by_m.y_m == 0.0)) return;
    std::vector<Selection> others = ui.group;
    if (!sameItem(ui.selection, moved)) others.push_back(ui.selection);
    std::vector<Selection> all = others;
    all.push_back(moved);
    // A pin moved by its own edit whose dump moves too: the dump carries it
    // again, so it is put back where its edit put it.
    const Scene& scene = doc.scene();
    std::optional<Pose> moved_pin;
    if (carriedByDump(scene, all, moved))
        if (const Pose* pin = selectedPose(scene, moved)) moved_pin = *pin;
    for (const Selection& item : others) {
        if (sameItem(item, moved) || carriedByDump(doc.scene(), all, item)) continue;
        if (item.kind == ItemKind::Outline) {
            doc.edit(kBarriersPart, [&](Scene& s) { move_outline(s, item.index, by_m); });
            continue;
        }
        const Pose* now = selectedPose(doc.scene(), item);
        if (!now) continue;  // gone since (an undo), or a reverse point the rule places
        setSelectedPose(doc, item, Pose{now->x_m + by_m.x_m, now->y_m + by_m.y_m, now->heading_rad});
    }
    if (moved_pin) setReversePoint(doc, moved.route, *moved_pin);
}

std::vector<Selection> selectedItems(CanvasState& ui) {
    validateGroup(ui);
    std::vector<Selection> items;
    if (ui.selection.kind == ItemKind::None) return items;
    items.push_back(ui.selection);
    items.insert(items.end(), ui.group.begin(), ui.group.end());
    return items;
}

bool deleteSelectedItems(Document& doc, CanvasState& ui) {
    std::vector<Selection> items = distinctItems(selectedItems(ui));
    if (items.empty()) return false;
    // Indices shift as items go: the higher go first, and what lives in a
    // route (its waypoints, its pin) before the pair or dump that makes it.
    const auto rank = [](const Selection& s) {
        switch (s.kind) {
            case ItemKind::Waypoint: return 0;
            case ItemKind::ReversePoint: return 1;
            case ItemKind::Outline: return 2;
            case ItemKind::Dump: return 3;
            default: return 4;
        }
    };
    std::stable_sort(items.begin(), items.end(), [&](const Selection& a, const Selection& b) {
        if (rank(a) != rank(b)) return rank(a) < rank(b);
        if (a.index != b.index) return a.index > b.index;
        return a.waypoint > b.waypoint;
    });
    int deleted = 0;
    for (Selection item : items) {
        if (deleteSelected(doc, item)) ++deleted;
    }
    ui.selection = Selection{};
    ui.group.clear();
    ui.group_leader = Selection{};
    if (items.size() > 1) ui.status = "Deleted " + std::to_string(deleted) + " of " + std::to_string(items.size()) + " selected";
    return deleted > 0;
}

bool duplicateSelectedItems(Document& doc, CanvasState& ui, Vec2 by_m) {
    std::vector<Selection> copies;
    for (Selection item : distinctItems(selectedItems(ui))) {
        if (duplicateSelected(doc, item, by_m)) copies.push_back(item);
    }
    if (copies.empty()) return false;
    ui.selection = copies.front();
    ui.group.assign(copies.begin() + 1, copies.end());
    ui.group_leader = ui.selection;
    return true;
}

bool turnSelectedItems(Document& doc, CanvasState& ui, double turn_rad) {
    const std::vector<Selection> items = selectedItems(ui);
    const Scene& scene = doc.scene();
    // The middle of the box round every position and vertex selected.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Vec2 lo{kInf, kInf}, hi{-kInf, -kInf};
    const auto cover = [&](Vec2 p) {
        lo = Vec2{std::min(lo.x_m, p.x_m), std::min(lo.y_m, p.y_m)};
        hi = Vec2{std::max(hi.x_m, p.x_m), std::max(hi.y_m, p.y_m)};
    };
    for (const Selection& item : items) {
        if (item.kind == ItemKind::Outline) {
            if (const Polygon* vertices = outline(scene, item.index))
                for (Vec2 v : *vertices) cover(v);
        } else if (const Pose* pose = selectedPose(scene, item)) {
            cover(pose->position());
        }
    }
    if (!(lo.x_m <= hi.x_m)) return false;
    const Vec2 centre{0.5 * (lo.x_m + hi.x_m), 0.5 * (lo.y_m + hi.y_m)};
    const double c = std::cos(turn_rad), s = std::sin(turn_rad);
    bool turned = false;
    for (const Selection& item : items) {
        if (item.kind == ItemKind::Outline) {
            doc.edit(kBarriersPart, [&](Scene& sc) { turned |= turn_outline(sc, item.index, centre, turn_rad); });
            continue;
        }
        if (carriedByDump(doc.scene(), items, item)) continue;
        const Pose* now = selectedPose(doc.scene(), item);
        if (!now) continue;  // the rule's reverse point: the rule faces it
        const Vec2 d = now->position() - centre;
        const Pose to{centre.x_m + c * d.x_m - s * d.y_m, centre.y_m + s * d.x_m + c * d.y_m,
                      wrap_two_pi(now->heading_rad + turn_rad)};
        if (item.kind == ItemKind::ReversePoint) {
            setReversePoint(doc, item.route, to);
            turned = true;
        } else {
            turned |= setSelectedPose(doc, item, to);
        }
    }
    return turned;
}

}  // namespace haulpath::ui
