#pragma once
// Edits of the selected item, through the document: moving or turning it, and
// deleting it (a pair with its routes' settings, a dump likewise, a waypoint,
// a reverse point's pin, a barrier, the boundary, or one of their vertices).
#include "document/document.h"
#include "document/selection.h"

namespace haulpath::ui {

// Sets the pose of the selected point (pins a reverse point). False when the
// selection has no pose to set.
bool setSelectedPose(Document& doc, const Selection& selection, const Pose& pose);

// Deletes the selected item and updates the selection: an outline whose vertex
// was deleted stays selected, anything else deleted leaves nothing selected.
// Returns whether anything changed (an outline keeps three vertices).
bool deleteSelected(Document& doc, Selection& selection);

// Copies the selected pair (from its entry or exit), dump or barrier, moved
// by `by_m`, and selects the copy. False (and no change) for anything else, or
// when the scene holds its most of them.
bool duplicateSelected(Document& doc, Selection& selection, Vec2 by_m);

// Adds a pair (a dump) around `centre_m` and returns it selected.
Selection addPair(Document& doc, Vec2 centre_m);
Selection addDump(Document& doc, Vec2 centre_m);

// A route's reverse point (now at `current`, pinned or the rule's) moved to
// `to`: its bearing follows the rule's best for each place (lined up with the
// dump when a minimum straight applies) unless the user turned its arrow
// before, i.e. a pinned point facing another way than the rule's keeps its
// bearing.
Pose movedReversePoint(const Scene& scene, const RouteKey& route, const Pose& current, bool pinned, Vec2 to);

// Pins a route's reverse point at `pose`, or unpins it when `pose` is empty.
void setReversePoint(Document& doc, const RouteKey& route, const std::optional<Pose>& pose);

}  // namespace haulpath::ui
