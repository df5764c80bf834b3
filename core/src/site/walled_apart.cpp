#include "haulpath/site/walled_apart.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "haulpath/geom/distance.h"

namespace haulpath {
namespace {

// Cells at most (a square kilometre at Table 1's truck's 2 m cells): past
// that the test says Unknown.
constexpr double kMaxCells = 250000.0;

}  // namespace

WalledApart walled_apart(const Obstacles& obstacles, const BodyShape& body, double margin_m, Vec2 from, Vec2 to) {
    WalledApart result;
    const double disc_m = std::min({body.half_width_m, body.rear_m, body.front_m}) + margin_m;
    result.disc_m = 2.0 * disc_m;
    if (!(disc_m > 0.0)) return result;
    // A cell is left out when its centre is nearer an outline's edge than
    // the disc less the cell's half diagonal: then none of it is ground the
    // rear axle may cross. Two cells kept that touch (their centres at most
    // a diagonal apart) are never on two sides of an outline, which would
    // pass within half that diagonal of one of them: so the fill never
    // crosses an outline, and needs no test of inside or outside. That holds
    // while a diagonal is less than the distance left out, for cells of half
    // the disc.
    const double cell_m = disc_m / 2.0;
    const double near_m = disc_m - cell_m * std::sqrt(0.5);
    Box extent;
    extent.add(from);
    extent.add(to);
    const Obstacles::Item* boundary = nullptr;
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
    const auto column_of = [&](double x_m) {
        return static_cast<std::size_t>(std::clamp((x_m - extent.min.x_m) / cell_m, 0.0, columns - 1.0));
    };
    const auto row_of = [&](double y_m) {
        return static_cast<std::size_t>(std::clamp((y_m - extent.min.y_m) / cell_m, 0.0, rows - 1.0));
    };
    const auto centre = [&](std::size_t i, std::size_t j) {
        return Vec2{extent.min.x_m + (static_cast<double>(i) + 0.5) * cell_m,
                    extent.min.y_m + (static_cast<double>(j) + 0.5) * cell_m};
    };
    // Every edge leaves out the cells near it, looked for in its box.
    std::vector<signed char> state(nx * ny, 0);  // 0 unseen, 1 reached, -1 left out
    for (const Obstacles::Item& item : obstacles.items()) {
        const Polygon& outline = *item.outline;
        for (std::size_t k = 0; k < outline.size(); ++k) {
            const Vec2 a = outline[k], b = outline[(k + 1) % outline.size()];
            const std::size_t i0 = column_of(std::min(a.x_m, b.x_m) - near_m), i1 = column_of(std::max(a.x_m, b.x_m) + near_m);
            const std::size_t j0 = row_of(std::min(a.y_m, b.y_m) - near_m), j1 = row_of(std::max(a.y_m, b.y_m) + near_m);
            for (std::size_t j = j0; j <= j1; ++j)
                for (std::size_t i = i0; i <= i1; ++i)
                    if (state[j * nx + i] == 0 && point_segment(centre(i, j), a, b).distance_m < near_m)
                        state[j * nx + i] = -1;
        }
    }
    const std::size_t fx = column_of(from.x_m), fy = row_of(from.y_m), tx = column_of(to.x_m), ty = row_of(to.y_m);
    if (state[fy * nx + fx] != 0 || state[ty * nx + tx] != 0) return result;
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
                s = 1;
                stack.push_back(cj * nx + ci);
            }
    }
    result.walled = Walled::Apart;
    return result;
}

}  // namespace haulpath
