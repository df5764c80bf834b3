#pragma once
// What the user has picked: one editable item, and one route.
#include <string>

#include "haulpath/scene/scene.h"

namespace haulpath::ui {

// A route is named by its pair and dump, so it survives reordering and undo.
struct RouteKey {
    std::string pair;
    std::string dump;

    bool empty() const { return pair.empty() && dump.empty(); }
    bool operator==(const RouteKey& other) const { return pair == other.pair && dump == other.dump; }
};

// An Outline is a barrier (index) or the site's boundary (index kBoundary).
enum class ItemKind { None, Entry, Exit, Dump, Waypoint, ReversePoint, Outline };

struct Selection {
    ItemKind kind = ItemKind::None;
    int index = -1;        // pair (Entry, Exit), dump (Dump) or barrier (Outline) index
    RouteKey route;        // Waypoint and ReversePoint
    WaypointList list = WaypointList::Outbound;
    int waypoint = -1;     // index in `list`
    int vertex = -1;       // Outline: the vertex picked, -1 for the whole outline
};

Selection outlineSelection(int which, int vertex = -1);
// An entry, exit or dump by its index; a waypoint or reverse point by its route.
Selection pointSelection(ItemKind kind, int index);
Selection routeSelection(ItemKind kind, const RouteKey& route, WaypointList list = WaypointList::Outbound,
                         int waypoint = -1);

// The pose a selection refers to, or nullptr when it no longer exists (an
// unpinned reverse point has no pose in the scene).
const Pose* selectedPose(const Scene& scene, const Selection& selection);
// Clears a selection whose item is gone (after a delete or an undo).
void validateSelection(const Scene& scene, Selection& selection);

}  // namespace haulpath::ui
