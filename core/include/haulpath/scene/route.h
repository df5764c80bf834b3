#pragma once
// A route is one entry/exit pair with one dump point: the turntable variant and
// the reversing variant share the outbound section and differ inbound.
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"
#include "haulpath/site/plan_memo.h"
#include "haulpath/site/reverse_arc_memo.h"

namespace haulpath {

// Each section is the shortest path through its waypoints; with
// solver.avoid_barriers (by default, when the site has barriers or a
// boundary), the best clear path found round them (site/leg_planner.h).
// `settings` may be null (no waypoints, no pinned reverse point, share 1).
// `memo`, when given, keeps the legs planned for the next solve of the same
// site; `reverse_arcs`, the reverse manoeuvres checked at the dumps for the
// other routes of this solve (one scene). The result is the same with or
// without them.
RouteResult solve_route(const Scene& scene, const EntryExitPair& pair, const DumpPoint& dump,
                        const RouteSettings* settings, PlanMemo* memo = nullptr,
                        ReverseArcMemo* reverse_arcs = nullptr);

}  // namespace haulpath
