#pragma once
// Route numbers on a map. The palette has kRoutePaletteSize colours; with
// more routes than that, two routes share a colour, so each route carries
// its number (its place in the solution, counted from 1) half way along its
// inbound leg, and beside its name in the legend and the tables. The inbound
// leg, not the whole trip: a trip's middle is often at the dump, where every
// route's would pile up, and the inbound legs are where the two variants of a
// route part.
#include <cstddef>
#include <optional>
#include <vector>

#include "haulpath/scene/solution.h"

namespace haulpath {

// Whether two of the routes, coloured by `colour_indices`, share a colour.
bool route_colours_repeat(const std::vector<int>& colour_indices);

// Where a variant's number goes: the pose half way along its inbound section
// (the first section when none is inbound), or nothing when it has no path.
std::optional<Pose> route_tag_pose(const VariantResult& variant);

}  // namespace haulpath
