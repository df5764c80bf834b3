#pragma once
// The bearing of a reverse point the user places by hand: where the truck
// stops is theirs, which way it faces follows the project's reverse rule until
// they turn it.
#include "haulpath/approach/approach_rules.h"
#include "haulpath/geom/geometry.h"
#include "haulpath/trip/cost_rates.h"
#include "haulpath/trip/truck.h"

namespace haulpath {

// The heading at `position` from which the truck reverses into `dump` the way
// the rule would have it: an arc (possibly none) then a straight of at least
// the rule's minimum, so a point on the dump's line faces along it, lined up.
// Of the (at most two: either hand, no loop of more than half a turn) such
// headings, the one that makes the approach from `from` quickest (`fastest`,
// `paper`) or cheapest (`cheapest`). Where none exists (the point is beside
// the dump, behind it, or nearer than the minimum straight),
// the heading that does so for the shortest forward and reverse paths through
// `position`, found on a scan of headings. Bounded work, deterministic.
double reverse_heading_at(Vec2 position, const Pose& from, const Pose& dump, const TruckParams& truck,
                          const CostRates& costs, const ApproachRules& rules, double fixed_inbound_m);

}  // namespace haulpath
