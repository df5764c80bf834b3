#pragma once
// Edits of the site's outlines, the barriers and the boundary, that keep them
// what a project file may hold: simple polygons of at most the file's number of
// vertices, within its coordinates, barriers named uniquely. An edit that would
// break any of that changes nothing and returns false.
#include <optional>
#include <string>

#include "haulpath/scene/scene.h"
#include "haulpath/site/clearance.h"

namespace haulpath {

// An outline is named by a barrier's index, or by kBoundary for the site's.
const Polygon* outline(const Scene& scene, int which);

// A name no barrier has yet: "Barrier 3".
std::string unique_barrier_name(const Scene& scene, const std::string& stem);

// Adds a barrier named after `stem`; returns its index, or -1 when the outline
// is not a simple polygon within the limits or the scene holds its most barriers.
int add_barrier(Scene& scene, const std::string& stem, BarrierKind kind, const Polygon& vertices);
bool delete_barrier(Scene& scene, int index);
// A copy of the barrier moved by `by_m`, named after it with a number ("Bund 4");
// its index, or -1 as add_barrier.
int duplicate_barrier(Scene& scene, int index, Vec2 by_m);
// False when `name` is empty, too long, or another barrier's.
bool rename_barrier(Scene& scene, int index, const std::string& name);

// Sets or clears the site's boundary.
bool set_boundary(Scene& scene, const std::optional<Polygon>& vertices);

// A vertex moved, inserted before `position` (clamped to the outline), or
// removed (an outline keeps three at least).
bool move_vertex(Scene& scene, int which, int vertex, Vec2 to_m);
bool insert_vertex(Scene& scene, int which, int position, Vec2 at_m);
bool delete_vertex(Scene& scene, int which, int vertex);
// The whole outline moved by `by_m`.
bool move_outline(Scene& scene, int which, Vec2 by_m);
// The whole outline turned by `turn_rad` (anticlockwise) about `centre_m`.
bool turn_outline(Scene& scene, int which, Vec2 centre_m, double turn_rad);

// Why `vertices` cannot be an outline of the site, or empty when it can.
std::optional<std::string> outline_problem(const Polygon& vertices);

}  // namespace haulpath
