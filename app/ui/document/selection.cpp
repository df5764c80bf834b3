#include "document/selection.h"

#include "haulpath/scene/outline_edits.h"

namespace haulpath::ui {

const Pose* selectedPose(const Scene& scene, const Selection& selection) {
    const auto in_range = [](int index, std::size_t size) {
        return index >= 0 && static_cast<std::size_t>(index) < size;
    };
    switch (selection.kind) {
        case ItemKind::Entry:
            return in_range(selection.index, scene.pairs.size()) ? &scene.pairs[selection.index].entry : nullptr;
        case ItemKind::Exit:
            return in_range(selection.index, scene.pairs.size()) ? &scene.pairs[selection.index].exit : nullptr;
        case ItemKind::Dump:
            return in_range(selection.index, scene.dumps.size()) ? &scene.dumps[selection.index].pose : nullptr;
        case ItemKind::Waypoint: {
            const RouteSettings* route = scene.route_settings(selection.route.pair, selection.route.dump);
            if (!route) return nullptr;
            const auto& list = waypoint_list(route->waypoints, selection.list);
            return in_range(selection.waypoint, list.size()) ? &list[selection.waypoint] : nullptr;
        }
        case ItemKind::ReversePoint: {
            const RouteSettings* route = scene.route_settings(selection.route.pair, selection.route.dump);
            return route && route->reverse_point ? &*route->reverse_point : nullptr;
        }
        case ItemKind::Outline:
        case ItemKind::None: break;
    }
    return nullptr;
}

Selection pointSelection(ItemKind kind, int index) {
    Selection s;
    s.kind = kind;
    s.index = index;
    return s;
}

Selection routeSelection(ItemKind kind, const RouteKey& route, WaypointList list, int waypoint) {
    Selection s;
    s.kind = kind;
    s.route = route;
    s.list = list;
    s.waypoint = waypoint;
    return s;
}

Selection outlineSelection(int which, int vertex) {
    Selection s;
    s.kind = ItemKind::Outline;
    s.index = which;
    s.vertex = vertex;
    return s;
}

void validateSelection(const Scene& scene, Selection& selection) {
    if (selection.kind == ItemKind::None) return;
    if (selection.kind == ItemKind::Outline) {
        const Polygon* vertices = outline(scene, selection.index);
        if (!vertices) {
            selection = Selection{};
        } else if (selection.vertex >= static_cast<int>(vertices->size())) {
            selection.vertex = -1;
        }
        return;
    }
    if (selection.kind == ItemKind::ReversePoint) {
        // An unpinned reverse point stays selectable: the inspector offers to pin it.
        bool pair_found = false, dump_found = false;
        for (const auto& pair : scene.pairs) pair_found = pair_found || pair.name == selection.route.pair;
        for (const auto& dump : scene.dumps) dump_found = dump_found || dump.name == selection.route.dump;
        if (!pair_found || !dump_found) selection = Selection{};
        return;
    }
    if (!selectedPose(scene, selection)) selection = Selection{};
}

}  // namespace haulpath::ui
