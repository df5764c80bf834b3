#include "haulpath/site/gap_passes.h"

#include <algorithm>

#include "haulpath/geom/distance.h"

namespace haulpath {
namespace {

// The narrowest place between two items' outlines narrower than `below_m`,
// edge to edge (edges that cross give 0), looking only at runs of edges
// whose boxes come that near: a barrier beside a long berm or the boundary
// is near few of its runs.
struct Narrowest {
    double width_m = INFINITY;
    Vec2 on_one, on_other;
};

Narrowest narrowest(const Obstacles::Item& one, const Obstacles::Item& other, double below_m) {
    Narrowest best;
    const Polygon& a = *one.outline;
    const Polygon& b = *other.outline;
    const std::size_t n = a.size(), m = b.size(), run = Obstacles::kChunkEdges;
    for (std::size_t ca = 0; ca < one.chunks.size(); ++ca)
        for (std::size_t cb = 0; cb < other.chunks.size(); ++cb) {
            if (box_distance(one.chunks[ca], other.chunks[cb]) >= std::min(below_m, best.width_m)) continue;
            for (std::size_t i = ca * run; i < std::min(n, (ca + 1) * run); ++i)
                for (std::size_t j = cb * run; j < std::min(m, (cb + 1) * run); ++j) {
                    const Closest c = segment_segment(a[i], a[(i + 1) % n], b[j], b[(j + 1) % m]);
                    if (c.distance_m < best.width_m) best = {c.distance_m, c.on_first, c.on_second};
                }
        }
    return best;
}

}  // namespace

std::vector<GapPass> gap_passes(const Obstacles& obstacles, std::size_t item, double from_m, double below_m) {
    std::vector<GapPass> passes;
    const std::vector<Obstacles::Item>& items = obstacles.items();
    const Obstacles::Item& one = items[item];
    for (std::size_t j = 0; j < items.size(); ++j) {
        const Obstacles::Item& other = items[j];
        if (j == item || other.barrier == one.barrier) continue;
        if (!one.keep_inside && !other.keep_inside && box_distance(one.box, other.box) >= below_m) continue;
        const Narrowest gap = narrowest(one, other, below_m);
        if (!(gap.width_m >= from_m && gap.width_m < below_m)) continue;
        if (!one.keep_inside && !other.keep_inside &&
            (point_in_polygon((*one.outline)[0], *other.outline) || point_in_polygon((*other.outline)[0], *one.outline)))
            continue;
        const Vec2 across = (1.0 / gap.width_m) * (gap.on_other - gap.on_one);
        passes.push_back({0.5 * (gap.on_one + gap.on_other), perp(across), gap.width_m, j});
    }
    return passes;
}

const std::vector<GapPass>& GapPassMemo::passes(const Obstacles& obstacles, std::size_t item, double from_m,
                                                double below_m) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto key = std::make_tuple(&obstacles, item, from_m, below_m);
    auto found = passes_.find(key);
    if (found == passes_.end()) found = passes_.emplace(key, gap_passes(obstacles, item, from_m, below_m)).first;
    return found->second;
}

}  // namespace haulpath
