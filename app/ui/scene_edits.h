#pragma once
// Edits of the scene's structure that keep it consistent: names stay unique,
// routes follow renamed and deleted pairs and dumps.
#include <string>

#include "haulpath/scene.h"
#include "selection.h"

namespace haulpath::ui {

// A name not yet used by any item in `taken`-style lists: "Dump 3".
std::string uniquePairName(const Scene& scene, const std::string& stem);
std::string uniqueDumpName(const Scene& scene, const std::string& stem);

// Adds a pair (entry south-west, exit south-east of `centre_m`, both heading
// north and south) or a dump at `centre_m`; returns its index.
int addPair(Scene& scene, Vec2 centre_m);
int addDump(Scene& scene, Vec2 centre_m);

void deletePair(Scene& scene, int index);
void deleteDump(Scene& scene, int index);
// Returns false (and changes nothing) when `name` is empty or taken.
bool renamePair(Scene& scene, int index, const std::string& name);
bool renameDump(Scene& scene, int index, const std::string& name);

// Deletes the selected item; a reverse point is unpinned. Returns whether
// anything changed.
bool deleteSelected(Scene& scene, const Selection& selection);

// Inserts `pose` into a route's waypoint list at `position`; returns its index.
int insertWaypoint(Scene& scene, const RouteKey& route, WaypointList list, int position, const Pose& pose);

// Which waypoint list a solved section's waypoints live in; false for the
// reverse leg, which runs straight into the dump and takes none.
bool waypointListOfSection(const std::string& section_name, bool reverse_variant, WaypointList& list);

}  // namespace haulpath::ui
