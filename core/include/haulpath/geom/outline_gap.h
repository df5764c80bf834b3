#pragma once
// The narrowest place between two outlines: the least distance between their
// edges, 0 where two edges meet (outlines that cross or touch leave no gap),
// and the pair of points where it is reached.
#include "haulpath/geom/polygon.h"

namespace haulpath {

struct OutlineGap {
    double width_m = INFINITY;
    Vec2 on_first;   // on the first outline
    Vec2 on_second;  // on the second

    Vec2 middle() const { return 0.5 * (on_first + on_second); }
};

OutlineGap outline_gap(const Polygon& first, const Polygon& second);

}  // namespace haulpath
