#pragma once
// Regions (Envelope's outlines) put together: the union of swept envelopes
// and discs, cut to a disc about a point. It measures the ground a dump's
// routes need (decision/ground_freed.h). Worked with Clipper (Angus Johnson's,
// libpolyclipping) in integer coordinates, as the envelopes are.
#include <vector>

#include "haulpath/geom/geometry.h"
#include "haulpath/site/envelope.h"

namespace haulpath {

struct Disc {
    Vec2 centre;
    double radius_m = 0.0;
};

// A disc is drawn as a polygon round it whose edges stay within this of its
// circle: far below what a plan of a pad shows, and a share of a square metre
// on a circle of hundreds of metres.
constexpr double kDiscToleranceM = 0.001;

// The union of `parts` and `discs`, cut to `within` when it is given. Each
// disc is a polygon about its circle, never inside it by more than
// kDiscToleranceM nor outside it at all for `within` (so nothing is counted
// beyond the radius) and never inside it for `discs` (so a disc's ground is
// all counted). `excess_m` is the parts' own, with the grid's rounding. Not
// `ok` when a part was not, or the coordinates are not finite.
Envelope region_union(const std::vector<const Envelope*>& parts, const std::vector<Disc>& discs,
                      const Disc* within = nullptr);

}  // namespace haulpath
