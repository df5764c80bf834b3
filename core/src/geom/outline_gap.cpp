#include "haulpath/geom/outline_gap.h"

#include "haulpath/geom/distance.h"

namespace haulpath {

OutlineGap outline_gap(const Polygon& first, const Polygon& second) {
    OutlineGap gap;
    const std::size_t n = first.size(), m = second.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < m; ++j) {
            // Edge to edge, so that two edges that cross give 0: vertex to
            // edge alone would find the crossing's nearest vertex instead.
            const Closest c = segment_segment(first[i], first[(i + 1) % n], second[j], second[(j + 1) % m]);
            if (c.distance_m < gap.width_m) {
                gap.width_m = c.distance_m;
                gap.on_first = c.on_first;
                gap.on_second = c.on_second;
            }
        }
    return gap;
}

}  // namespace haulpath
