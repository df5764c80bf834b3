#pragma once
// Edits of a scene's structure that keep it consistent: names stay unique and
// not empty, and a route's settings (and a dump's own turntable figures)
// follow its pair and dump when they are renamed, copied or deleted.
#include <optional>
#include <string>

#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// A name no pair (dump) has yet: "Pair 3".
std::string unique_pair_name(const Scene& scene, const std::string& stem);
std::string unique_dump_name(const Scene& scene, const std::string& stem);

// Adds a pair (entry south-west of `centre_m` heading north, exit south-east
// heading south) or a dump at `centre_m` exiting south; returns its index.
int add_pair(Scene& scene, Vec2 centre_m);
int add_dump(Scene& scene, Vec2 centre_m);

// A copy of the pair (dump) moved by `by_m`, named after it with a number
// ("West 3"), with its routes' trip shares; a dump's copy takes its pinned
// reverse points too, moved with it (they belong to the dump, as in
// move_dump). Waypoints stay with the original's paths. Returns the copy's index, or -1 when `index` is
// out of range, the scene holds its most pairs (dumps), or the copy would
// leave the coordinates a project may hold.
int duplicate_pair(Scene& scene, int index, Vec2 by_m);
int duplicate_dump(Scene& scene, int index, Vec2 by_m);

// The stem a copy is numbered from: `name` cut, at a character boundary, to
// leave room for " 1000" within the longest name a file holds.
std::string copy_stem(const std::string& name);

// Removes the pair (dump) and every route setting that names it. False when
// `index` is out of range.
bool delete_pair(Scene& scene, int index);
bool delete_dump(Scene& scene, int index);

// Moves (and turns) the dump to `pose`, carrying every pinned reverse point
// of its routes with it: a pinned reverse point is where the truck lines up
// for that dump ("34 m out, then straight back in"), so it keeps its offset
// and bearing in the dump's frame. False when `index` is out of range.
bool move_dump(Scene& scene, int index, const Pose& pose);

// A reverse point for the route at `position`, facing as the project's rule
// would have it (approach/reverse_heading.h): what a drag of the point gives
// until the user turns its bearing. The approach runs from the route's last
// reversing waypoint, or its entry. Nullopt when the route's pair or dump is
// not in the scene.
std::optional<Pose> reverse_point_following_rule(const Scene& scene, const std::string& pair,
                                                 const std::string& dump, Vec2 position);

// Renames the pair (dump) and the route settings that name it. False (and no
// change) when `name` is empty, longer than the file allows, or another pair
// (dump) has it.
bool rename_pair(Scene& scene, int index, const std::string& name);
bool rename_dump(Scene& scene, int index, const std::string& name);

// Inserts `pose` into a route's waypoint list at `position` (clamped to the
// list); returns the index it got.
int insert_waypoint(Scene& scene, const std::string& pair, const std::string& dump, WaypointList list,
                    int position, const Pose& pose);
// False when there is no such waypoint.
bool delete_waypoint(Scene& scene, const std::string& pair, const std::string& dump, WaypointList list,
                     int index);

// The waypoint list that holds the waypoints of a solved section; none for the
// reverse leg, which runs straight into the dump and takes none.
std::optional<WaypointList> waypoint_list_of_section(SectionKind section, bool reverse_variant);

}  // namespace haulpath
