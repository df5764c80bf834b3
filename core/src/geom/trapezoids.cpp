#include "haulpath/geom/trapezoids.h"

#include <algorithm>

namespace haulpath {

namespace {

// An edge that is not horizontal, from its lower end to its upper.
struct Edge {
    Vec2 low, high;
    double x_at(double y_m) const {
        // The ends exactly, so that neighbouring slabs share their corners.
        if (y_m == low.y_m) return low.x_m;
        if (y_m == high.y_m) return high.x_m;
        return low.x_m + (y_m - low.y_m) * (high.x_m - low.x_m) / (high.y_m - low.y_m);
    }
};

struct Crossing {
    double mid_x_m, bottom_x_m, top_x_m;
};

}  // namespace

std::vector<Trapezoid> trapezoids(const std::vector<Polygon>& outlines) {
    std::vector<Edge> edges;
    std::vector<double> heights;
    for (const Polygon& outline : outlines) {
        for (std::size_t i = 0; i < outline.size(); ++i) {
            const Vec2 a = outline[i], b = outline[(i + 1) % outline.size()];
            heights.push_back(a.y_m);
            if (a.y_m == b.y_m) continue;  // horizontal edges bound no slab from the side
            edges.push_back(a.y_m < b.y_m ? Edge{a, b} : Edge{b, a});
        }
    }
    std::sort(heights.begin(), heights.end());
    heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
    std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.low.y_m < b.low.y_m; });

    // A sweep upwards: the edges spanning the current slab are those begun at
    // or below its bottom and not yet ended at or below it.
    std::vector<Trapezoid> pieces;
    std::vector<const Edge*> active;
    std::vector<Crossing> crossings;
    std::size_t next = 0;
    for (std::size_t h = 0; h + 1 < heights.size(); ++h) {
        const double bottom = heights[h], top = heights[h + 1];
        active.erase(std::remove_if(active.begin(), active.end(), [&](const Edge* e) { return e->high.y_m <= bottom; }),
                     active.end());
        while (next < edges.size() && edges[next].low.y_m <= bottom) active.push_back(&edges[next++]);
        crossings.clear();
        const double mid = 0.5 * (bottom + top);
        for (const Edge* e : active) crossings.push_back({e->x_at(mid), e->x_at(bottom), e->x_at(top)});
        std::sort(crossings.begin(), crossings.end(),
                  [](const Crossing& a, const Crossing& b) { return a.mid_x_m < b.mid_x_m; });
        // Even-odd: inside between the first and second crossing, the third and fourth...
        for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
            const Crossing &l = crossings[i], &r = crossings[i + 1];
            if (r.mid_x_m <= l.mid_x_m) continue;  // two edges meeting at a vertex: nothing between
            pieces.push_back({bottom, top, l.bottom_x_m, r.bottom_x_m, l.top_x_m, r.top_x_m});
        }
    }
    return pieces;
}

}  // namespace haulpath
