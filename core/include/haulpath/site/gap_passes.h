#pragma once
// Where a path threads between two obstacles: the narrowest place between two
// of the site's outlines, when the body fits through it with little to spare.
// Poses just outside the corners miss such a gap (from a corner on either side
// the body is pointed across it, not through it), so the planner adds poses on
// the line straight through its middle.
#include <vector>

#include "haulpath/site/clearance.h"

namespace haulpath {

struct GapPass {
    Vec2 middle;         // halfway between the closest points
    Vec2 through;        // unit, square to the line between them
    double width_m = 0.0;
    std::size_t other = 0;  // the other item's index
};

// The passes between item `item` of `obstacles` and each other item, as wide
// as `from_m` and narrower than `below_m`. Outlines that cross or touch leave
// none, nor do two barriers one inside the other.
std::vector<GapPass> gap_passes(const Obstacles& obstacles, std::size_t item, double from_m, double below_m);

}  // namespace haulpath
