#include "scene_edits.h"

#include <algorithm>

namespace haulpath::ui {

namespace {

template <class Items>
bool nameTaken(const Items& items, const std::string& name, int except_index) {
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (static_cast<int>(i) != except_index && items[i].name == name) return true;
    }
    return false;
}

template <class Items>
std::string uniqueName(const Items& items, const std::string& stem) {
    for (std::size_t n = items.size() + 1;; ++n) {
        std::string name = stem + " " + std::to_string(n);
        if (!nameTaken(items, name, -1)) return name;
    }
}

}  // namespace

std::string uniquePairName(const Scene& scene, const std::string& stem) { return uniqueName(scene.pairs, stem); }
std::string uniqueDumpName(const Scene& scene, const std::string& stem) { return uniqueName(scene.dumps, stem); }

int addPair(Scene& scene, Vec2 centre_m) {
    EntryExitPair pair;
    pair.name = uniquePairName(scene, "Pair");
    pair.entry = {centre_m.x_m - 30.0, centre_m.y_m - 120.0, heading_from_bearing_rad(0.0)};
    pair.exit = {centre_m.x_m + 30.0, centre_m.y_m - 120.0, heading_from_bearing_rad(180.0)};
    scene.pairs.push_back(pair);
    return static_cast<int>(scene.pairs.size()) - 1;
}

int addDump(Scene& scene, Vec2 centre_m) {
    DumpPoint dump;
    dump.name = uniqueDumpName(scene, "Dump");
    dump.pose = {centre_m.x_m, centre_m.y_m, heading_from_bearing_rad(180.0)};
    scene.dumps.push_back(dump);
    return static_cast<int>(scene.dumps.size()) - 1;
}

void deletePair(Scene& scene, int index) {
    if (index < 0 || index >= static_cast<int>(scene.pairs.size())) return;
    const std::string name = scene.pairs[index].name;
    scene.pairs.erase(scene.pairs.begin() + index);
    scene.routes.erase(std::remove_if(scene.routes.begin(), scene.routes.end(),
                                      [&](const RouteSettings& r) { return r.pair == name; }),
                       scene.routes.end());
}

void deleteDump(Scene& scene, int index) {
    if (index < 0 || index >= static_cast<int>(scene.dumps.size())) return;
    const std::string name = scene.dumps[index].name;
    scene.dumps.erase(scene.dumps.begin() + index);
    scene.routes.erase(std::remove_if(scene.routes.begin(), scene.routes.end(),
                                      [&](const RouteSettings& r) { return r.dump == name; }),
                       scene.routes.end());
}

bool renamePair(Scene& scene, int index, const std::string& name) {
    if (index < 0 || index >= static_cast<int>(scene.pairs.size())) return false;
    if (name.empty() || nameTaken(scene.pairs, name, index)) return false;
    for (auto& route : scene.routes) {
        if (route.pair == scene.pairs[index].name) route.pair = name;
    }
    scene.pairs[index].name = name;
    return true;
}

bool renameDump(Scene& scene, int index, const std::string& name) {
    if (index < 0 || index >= static_cast<int>(scene.dumps.size())) return false;
    if (name.empty() || nameTaken(scene.dumps, name, index)) return false;
    for (auto& route : scene.routes) {
        if (route.dump == scene.dumps[index].name) route.dump = name;
    }
    scene.dumps[index].name = name;
    return true;
}

bool deleteSelected(Scene& scene, const Selection& selection) {
    switch (selection.kind) {
        case ItemKind::Entry:
        case ItemKind::Exit:
            if (selection.index < 0 || selection.index >= static_cast<int>(scene.pairs.size())) return false;
            deletePair(scene, selection.index);
            return true;
        case ItemKind::Dump:
            if (selection.index < 0 || selection.index >= static_cast<int>(scene.dumps.size())) return false;
            deleteDump(scene, selection.index);
            return true;
        case ItemKind::Waypoint: {
            if (!selectedPose(scene, selection)) return false;
            auto& list = waypointList(scene.route_settings_for_edit(selection.route.pair, selection.route.dump),
                                      selection.list);
            list.erase(list.begin() + selection.waypoint);
            return true;
        }
        case ItemKind::ReversePoint: {
            if (!selectedPose(scene, selection)) return false;
            scene.route_settings_for_edit(selection.route.pair, selection.route.dump).reverse_point.reset();
            return true;
        }
        case ItemKind::None: break;
    }
    return false;
}

int insertWaypoint(Scene& scene, const RouteKey& route, WaypointList list, int position, const Pose& pose) {
    auto& waypoints = waypointList(scene.route_settings_for_edit(route.pair, route.dump), list);
    position = std::clamp(position, 0, static_cast<int>(waypoints.size()));
    waypoints.insert(waypoints.begin() + position, pose);
    return position;
}

bool waypointListOfSection(const std::string& section_name, bool reverse_variant, WaypointList& list) {
    if (section_name == "outbound") {
        list = WaypointList::Outbound;
        return true;
    }
    if (section_name == "inbound") {
        list = reverse_variant ? WaypointList::InboundReverse : WaypointList::InboundTurntable;
        return true;
    }
    return false;
}

}  // namespace haulpath::ui
