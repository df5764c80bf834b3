#include "haulpath/site/region_union.h"

#include <algorithm>
#include <cmath>

#include <clipper.hpp>

namespace haulpath {

namespace {

// As the envelopes: 1e4 per metre (0.1 mm), coordinates kept under Clipper's
// loRange so that it stays in 64-bit arithmetic; a wider spread takes a
// coarser grid.
constexpr double kUnionGridPerM = 1e4;
constexpr double kUnionMaxGridCoord = 1e9;
// A disc of a radius so large that its polygon would need more sides than
// this takes coarser ones: a circle of 10 km still keeps to a centimetre.
constexpr int kMaxDiscSides = 8192;

struct UnionGrid {
    Vec2 origin;
    double per_m = kUnionGridPerM;
    ClipperLib::IntPoint to_int(Vec2 p) const {
        return {static_cast<ClipperLib::cInt>(std::llround((p.x_m - origin.x_m) * per_m)),
                static_cast<ClipperLib::cInt>(std::llround((p.y_m - origin.y_m) * per_m))};
    }
    Vec2 to_world(const ClipperLib::IntPoint& p) const {
        return {origin.x_m + static_cast<double>(p.X) / per_m, origin.y_m + static_cast<double>(p.Y) / per_m};
    }
};

// The sides of a regular polygon whose edges keep within the tolerance of
// the circle: the sagitta r (1 - cos(pi / n)) at most the tolerance.
int disc_sides(double radius_m) {
    if (!(radius_m > kDiscToleranceM)) return 8;
    const double half_step_rad = std::acos(1.0 - kDiscToleranceM / radius_m);
    const double sides = std::ceil(kPi / half_step_rad);
    return static_cast<int>(std::clamp(sides, 8.0, static_cast<double>(kMaxDiscSides)));
}

// Counter-clockwise. Inscribed (its vertices on the circle) or circumscribed
// (its edges' midpoints on it).
ClipperLib::Path disc_path(const UnionGrid& grid, const Disc& disc, bool circumscribed) {
    const int n = disc_sides(disc.radius_m);
    const double step_rad = 2.0 * kPi / n;
    const double r_m = circumscribed ? disc.radius_m / std::cos(0.5 * step_rad) : disc.radius_m;
    ClipperLib::Path path;
    path.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        const double a = k * step_rad;
        path.push_back(grid.to_int(disc.centre + Vec2{r_m * std::cos(a), r_m * std::sin(a)}));
    }
    return path;
}

bool finite(Vec2 p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m); }

}  // namespace

Envelope region_union(const std::vector<const Envelope*>& parts, const std::vector<Disc>& discs,
                      const Disc* within) {
    Envelope region;
    const auto fail = [&]() {
        region = Envelope{};
        region.ok = false;
        region.excess_m = INFINITY;
        return region;
    };
    // The grid about the disc cut to, or the first point given.
    UnionGrid grid;
    bool placed = false;
    if (within) {
        if (!finite(within->centre) || !(within->radius_m >= 0.0) || !std::isfinite(within->radius_m)) return fail();
        grid.origin = within->centre;
        placed = true;
    }
    double extent_m = within ? within->radius_m : 0.0;
    for (const Envelope* part : parts) {
        if (!part->ok) return fail();
        region.excess_m = std::max(region.excess_m, part->excess_m);
        for (const Polygon& outline : part->outlines) {
            for (Vec2 p : outline) {
                if (!finite(p)) return fail();
                if (!placed) {
                    grid.origin = p;
                    placed = true;
                }
                extent_m = std::max(extent_m, std::max(std::fabs(p.x_m - grid.origin.x_m), std::fabs(p.y_m - grid.origin.y_m)));
            }
        }
    }
    for (const Disc& disc : discs) {
        if (!finite(disc.centre) || !std::isfinite(disc.radius_m) || !(disc.radius_m > 0.0)) return fail();
        if (!placed) {
            grid.origin = disc.centre;
            placed = true;
        }
        extent_m = std::max(extent_m, norm(disc.centre - grid.origin) + 1.1 * disc.radius_m);
    }
    if (!placed) return region;
    grid.per_m = std::min(kUnionGridPerM, kUnionMaxGridCoord / std::max(extent_m, 1.0));
    // A coarse grid's rounding, far past the tolerances, says the spread is
    // not one site's.
    if (grid.per_m < 100.0) return fail();
    region.excess_m += 1.0 / grid.per_m;

    ClipperLib::Paths subject;
    for (const Envelope* part : parts) {
        for (const Polygon& outline : part->outlines) {
            ClipperLib::Path path;
            path.reserve(outline.size());
            for (Vec2 p : outline) path.push_back(grid.to_int(p));
            subject.push_back(std::move(path));
        }
    }
    for (const Disc& disc : discs) subject.push_back(disc_path(grid, disc, true));

    ClipperLib::Paths result;
    ClipperLib::Clipper clipper;
    clipper.AddPaths(subject, ClipperLib::ptSubject, true);
    if (within) {
        if (within->radius_m > 0.0) clipper.AddPath(disc_path(grid, *within, false), ClipperLib::ptClip, true);
        clipper.Execute(ClipperLib::ctIntersection, result, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    } else {
        clipper.Execute(ClipperLib::ctUnion, result, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    }
    region.outlines.reserve(result.size());
    for (const ClipperLib::Path& path : result) {
        Polygon outline;
        outline.reserve(path.size());
        for (const ClipperLib::IntPoint& p : path) outline.push_back(grid.to_world(p));
        region.outlines.push_back(std::move(outline));
    }
    return region;
}

}  // namespace haulpath
