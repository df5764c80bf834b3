#pragma once
// Where a path threads between two obstacles: the narrowest place between two
// of the site's outlines, when the body fits through it with little to spare.
// Poses just outside the corners miss such a gap (from a corner on either side
// the body is pointed across it, not through it), so the planner adds poses on
// the line straight through its middle.
#include <map>
#include <mutex>
#include <tuple>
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

// gap_passes worked out once for the many legs planned round the same
// obstacles (a route's fifty or more, each including the items in its way).
class GapPassMemo {
public:
    // The same as gap_passes; the obstacles must outlive the memo.
    const std::vector<GapPass>& passes(const Obstacles& obstacles, std::size_t item, double from_m, double below_m);

private:
    std::mutex mutex_;
    std::map<std::tuple<const Obstacles*, std::size_t, double, double>, std::vector<GapPass>> passes_;
};

}  // namespace haulpath
