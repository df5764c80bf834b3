#pragma once
// A route is one entry/exit pair with one dump point: the turntable variant and
// the reversing variant share the outbound section and differ inbound.
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// A section through `waypoints` in order, each leg the shortest Dubins path;
// the section's form joins the legs' forms with '+'.
Section waypoint_section(SectionKind kind, const Pose& from, const std::vector<Pose>& waypoints,
                         const Pose& to, double turning_radius_m, WordSet words);

// `settings` may be null (no waypoints, no pinned reverse point, share 1).
RouteResult solve_route(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump,
                        const RouteSettings* settings);

}  // namespace haulpath
