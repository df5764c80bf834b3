#pragma once
// Edits of the selected item, through the document: moving or turning it, and
// deleting it (a pair with its routes' settings, a dump likewise, a waypoint,
// a reverse point's pin, a barrier, the boundary, or one of their vertices).
#include "document.h"
#include "selection.h"

namespace haulpath::ui {

// Sets the pose of the selected point (pins a reverse point). False when the
// selection has no pose to set.
bool setSelectedPose(Document& doc, const Selection& selection, const Pose& pose);

// Deletes the selected item and updates the selection: an outline whose vertex
// was deleted stays selected, anything else deleted leaves nothing selected.
// Returns whether anything changed (an outline keeps three vertices).
bool deleteSelected(Document& doc, Selection& selection);

// Adds a pair (a dump) around `centre_m` and returns it selected.
Selection addPair(Document& doc, Vec2 centre_m);
Selection addDump(Document& doc, Vec2 centre_m);

// Pins a route's reverse point at `pose`, or unpins it when `pose` is empty.
void setReversePoint(Document& doc, const RouteKey& route, const std::optional<Pose>& pose);

}  // namespace haulpath::ui
