#include "haulpath/site/walled_apart.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/geom/distance.h"

namespace haulpath {
namespace {

// Cells at most (a square kilometre at Table 1's truck's 2 m cells): past
// that the test says Unknown. Each message of a leg with no path may ask it,
// so its work stays a few milliseconds.
constexpr double kMaxCells = 250000.0;

// The least distance from `p` to an outline's edges, looking only at runs of
// edges nearer than `within_m` (INFINITY when none is).
double distance_within(const Obstacles::Item& item, Vec2 p, double within_m) {
    const Polygon& outline = *item.outline;
    const std::size_t n = outline.size(), run = Obstacles::kChunkEdges;
    Box point;
    point.add(p);
    double least_m = INFINITY;
    for (std::size_t c = 0; c < item.chunks.size(); ++c) {
        if (box_distance(point, item.chunks[c]) >= std::min(within_m, least_m)) continue;
        for (std::size_t i = c * run; i < std::min(n, (c + 1) * run); ++i)
            least_m = std::min(least_m, point_segment(p, outline[i], outline[(i + 1) % n]).distance_m);
    }
    return least_m;
}

}  // namespace

WalledApart walled_apart(const Obstacles& obstacles, const BodyShape& body, double margin_m, Vec2 from, Vec2 to) {
    WalledApart result;
    const double disc_m = std::min({body.half_width_m, body.rear_m, body.front_m}) + margin_m;
    result.disc_m = 2.0 * disc_m;
    if (!(disc_m > 0.0)) return result;
    // Cells small enough that one partly inside an outline lies wholly
    // within the disc of its edge: a half diagonal of a quarter of the disc.
    const double cell_m = disc_m / 2.0;
    const double half_diagonal_m = cell_m * std::sqrt(0.5);
    const Obstacles::Item* boundary = nullptr;
    Box extent;
    extent.add(from);
    extent.add(to);
    for (const Obstacles::Item& item : obstacles.items()) {
        if (item.keep_inside) boundary = &item;
        extent.add(item.box);
    }
    // With no boundary the ground goes on round everything: a ring of cells
    // beyond every outline joins all that reaches it.
    if (boundary) extent = boundary->box;
    extent = extent.grown(disc_m + 2.0 * cell_m);
    const double columns = std::ceil((extent.max.x_m - extent.min.x_m) / cell_m);
    const double rows = std::ceil((extent.max.y_m - extent.min.y_m) / cell_m);
    if (!(columns * rows <= kMaxCells)) return result;
    const auto within = [&](Vec2 p) {
        return p.x_m >= extent.min.x_m && p.x_m < extent.max.x_m && p.y_m >= extent.min.y_m && p.y_m < extent.max.y_m;
    };
    if (!within(from) || !within(to)) return result;
    const auto nx = static_cast<std::size_t>(columns), ny = static_cast<std::size_t>(rows);
    const auto cell_of = [&](Vec2 p) {
        return std::pair{std::min(nx - 1, static_cast<std::size_t>((p.x_m - extent.min.x_m) / cell_m)),
                         std::min(ny - 1, static_cast<std::size_t>((p.y_m - extent.min.y_m) / cell_m))};
    };
    // A cell is left out when its centre is within the disc of an outline by
    // more than the half diagonal, or inside a barrier, or outside the
    // boundary.
    const auto open = [&](std::size_t i, std::size_t j) {
        const Vec2 q{extent.min.x_m + (static_cast<double>(i) + 0.5) * cell_m,
                     extent.min.y_m + (static_cast<double>(j) + 0.5) * cell_m};
        const double near_m = disc_m - half_diagonal_m;
        for (const Obstacles::Item& item : obstacles.items()) {
            Box point;
            point.add(q);
            if (!item.keep_inside && box_distance(point, item.box) >= near_m) continue;
            if (distance_within(item, q, near_m) < near_m) return false;
            if (point_in_polygon(q, *item.outline) != item.keep_inside) return false;
        }
        return true;
    };
    std::vector<signed char> state(nx * ny, 0);  // 0 unseen, 1 open and reached, -1 left out
    const auto [fx, fy] = cell_of(from);
    const auto [tx, ty] = cell_of(to);
    if (!open(fx, fy) || !open(tx, ty)) return result;
    std::vector<std::size_t> stack{fy * nx + fx};
    state[fy * nx + fx] = 1;
    while (!stack.empty()) {
        const std::size_t at = stack.back();
        stack.pop_back();
        const std::size_t i = at % nx, j = at / nx;
        if (i == tx && j == ty) {
            result.walled = Walled::Joined;
            return result;
        }
        // Eight neighbours: a path may pass from a cell to one it meets at a
        // corner.
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                if ((di == 0 && dj == 0) || (di < 0 && i == 0) || (dj < 0 && j == 0) || (di > 0 && i + 1 == nx) ||
                    (dj > 0 && j + 1 == ny))
                    continue;
                const std::size_t ci = di < 0 ? i - 1 : i + static_cast<std::size_t>(di);
                const std::size_t cj = dj < 0 ? j - 1 : j + static_cast<std::size_t>(dj);
                signed char& s = state[cj * nx + ci];
                if (s != 0) continue;
                s = open(ci, cj) ? 1 : -1;
                if (s == 1) stack.push_back(cj * nx + ci);
            }
    }
    result.walled = Walled::Apart;
    return result;
}

}  // namespace haulpath
